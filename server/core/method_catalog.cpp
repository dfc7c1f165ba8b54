#include "server/core/method_catalog.h"

#include "server/core/job_defaults.h"
#include "server/core/job_validation.h"

namespace dacrt::server {
namespace {

struct MethodText {
  const char* name;
  const char* description;
  const char* paper;
};

// The README's method table, in words a client can show.
constexpr MethodText kMethods[] = {
    {"afra",
     "Divide-and-conquer ray tracing without an acceleration structure: binned SAH split, every child's rays "
     "filtered, near child from the first ray's direction.",
     "A. T. Áfra, Incoherent Ray Tracing without Acceleration Structures, Eurographics 2012 (short papers)"},
    {"ours",
     "DACRT with ray sampling: split cost from 100 sampled rays, traversal order from the samples, and no ray "
     "filtering for a child most sampled rays hit.",
     "K. Nabata, K. Iwasaki, Y. Dobashi, T. Nishita, Efficient Divide-And-Conquer Ray Tracing using Ray Sampling, "
     "HPG 2013"},
    {"embree",
     "Embree 3 tracing the same ray streams (a BVH built per render, build time counted): the reference.",
     "I. Wald, S. Woop, C. Benthin, G. S. Johnson, M. Ernst, Embree: A Kernel Framework for Efficient CPU Ray "
     "Tracing, ACM TOG 33(4), 2014"},
};

void add(v1::Method& method, const char* name, const char* type, const std::string& default_value,
         const std::string& minimum, const std::string& maximum, const char* description) {
  v1::MethodParameter& p = *method.add_parameters();
  p.set_name(name);
  p.set_type(type);
  p.set_default_value(default_value);
  p.set_minimum(minimum);
  p.set_maximum(maximum);
  p.set_description(description);
}

void add_parameters(v1::Method& method, const JobBounds& bounds) {
  const ServiceLimits& l = bounds.limits;
  const JobDefaults d = job_defaults(l);  // within this server's limits
  using std::to_string;
  add(method, "sceneId", "string", "", "", "",
      "Required: an uploaded scene's id (64 hex digits) or \"cornell\", the built-in scene");
  add(method, "width", "int32", to_string(d.width), "1", to_string(l.max_image_side), "Image width in pixels");
  add(method, "height", "int32", to_string(d.height), "1", to_string(l.max_image_side), "Image height in pixels");
  add(method, "spp", "int32", to_string(d.spp), "1", to_string(l.max_spp),
      ("Samples per pixel; width x height x spp must not exceed " + to_string(l.max_pixel_samples) +
       " (left out: the default, or fewer, at least 1, where the default would exceed it)")
          .c_str());
  add(method, "bounces", "int32", to_string(d.bounces), "0", to_string(l.max_bounces),
      "Maximum path depth; 0 shows emitters and the environment directly");
  add(method, "method", "string", kDefaultMethod, "", "", "afra, ours or embree");
  add(method, "seed", "uint64", to_string(kDefaultSeed), "0", "18446744073709551615",
      "Random seed; the same job and seed give the same image");
  add(method, "threads", "int32", to_string(kDefaultThreads), "0", to_string(bounds.max_threads),
      "Render threads; 0: what the server gives each job");
  add(method, "camera", "Camera", "", "", "",
      "{\"index\": N} for the scene's camera N, or {\"pose\": {\"eye\", \"target\", \"up\" (default +y), "
      "\"fovYDegrees\" (default 45, in (0, 180))}}; unset: the scene's first camera, or a framing of its bounds");
  add(method, "environment", "Environment", "{\"radiance\":{\"x\":0,\"y\":0,\"z\":0}}", "0", "1000000",
      "Constant radiance of rays that leave the scene, linear RGB, each component in [0, 1e6]");
  add(method, "aovs", "bool", kDefaultAovs ? "true" : "false", "", "",
      "Also write albedo, normal and depth layers into the EXR");
  add(method, "clientToken", "string", "", "", to_string(kMaxClientTokenLength) + " characters",
      "Idempotency: a job submitted again with the same token (or Idempotency-Key header) returns the first job");
  add(method, "name", "string", "", "", to_string(kMaxJobNameLength) + " characters",
      "What the client calls the job (printable ASCII); GET /v1/jobs?name= filters on it");
  add(method, "labels", "map<string, string>", "{}", "", to_string(kMaxJobLabels) + " labels",
      "Keys [a-z][a-z0-9_-]{0,62}, values of at most 63 printable ASCII characters; GET /v1/jobs?label=key=value "
      "filters on them");
  add(method, "priority", "int32", "0", to_string(kMinJobPriority), to_string(kMaxJobPriority),
      "Higher runs first; jobs of one priority run in the order they were queued");
  add(method, "referenceJobId", "string", "", "", "",
      "A succeeded job of the same width and height: the image's RMSE, relative MSE and PSNR against its image "
      "go into the statistics (as dacrt-render --reference)");
}

}  // namespace

v1::ListMethodsResponse method_catalog(const JobBounds& bounds) {
  v1::ListMethodsResponse response;
  for (const MethodText& text : kMethods) {
    v1::Method& method = *response.add_methods();
    method.set_name(text.name);
    method.set_description(text.description);
    method.set_paper(text.paper);
    add_parameters(method, bounds);
  }
  return response;
}

}  // namespace dacrt::server
