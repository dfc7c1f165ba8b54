#pragma once
// The dynamic benchmark's printed table: per kind and image size, the rays per triangle and each method's median
// frame time (build + trace, warm and cold), then the crossovers.

#include <ostream>

#include "dynamic_bench.h"

namespace dacrt::bench {

void print_dynamic_table(const DynamicRun& run, std::ostream& out);

}  // namespace dacrt::bench
