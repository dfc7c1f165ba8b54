#pragma once
// How dacrt-bench shows an --explain-mismatches result: the class counts with a count per reason and a few
// examples in the log, and every checked ray as a CSV line for looking at distributions.

#include <ostream>
#include <string>

#include "mismatch_explainer.h"

namespace dacrt::bench {

/// The class counts and the first `examples` rays of each class, one per line, indented by `indent`.
void print_explanation(const MismatchExplanation& e, const std::string& reference, const std::string& other,
                       size_t examples, const std::string& indent, std::ostream& out);

/// Every sampled ray as one CSV line (header first), for looking at distributions.
void write_explanation_csv(const MismatchExplanation& e, const RayStream& rays, const std::string& label,
                           bool header, std::ostream& out);

}  // namespace dacrt::bench
