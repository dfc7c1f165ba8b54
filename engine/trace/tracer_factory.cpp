#include <stdexcept>
#include <string>

#include "dacrt/dacrt_tracer.h"
#include "embree_ref/embree_tracer.h"
#include "trace/naive_tracer.h"
#include "trace/tracer.h"

namespace dacrt {

std::vector<std::string> tracer_names() { return {"naive", "afra", "ours", "embree"}; }

std::unique_ptr<Tracer> make_tracer(std::string_view method, const TracerOptions& options, bool keep_mechanisms) {
  if (method == "naive") return std::make_unique<NaiveTracer>(options);
  if (method == "embree") return make_embree_tracer(options);
  if (method == "afra" || method == "ours") {
    TracerOptions dacrt_options = options;
    if (!keep_mechanisms) {
      const bool ours = method == "ours";
      dacrt_options.dacrt.ray_sampled_split_cost = ours;
      dacrt_options.dacrt.sampled_traversal_order = ours;
      dacrt_options.dacrt.skip_filtering = ours;
    }
    return std::make_unique<DacrtTracer>(std::string(method), dacrt_options);
  }
  throw std::invalid_argument("unknown tracing method '" + std::string(method) +
                              "' (expected one of: naive, afra, ours, embree)");
}

}  // namespace dacrt
