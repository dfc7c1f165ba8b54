#pragma once
// The HTTP API's routes in one table: the server registers exactly these with cpp-httplib, the pre-routing step
// uses them to tell an unknown path (404) from a known path asked with the wrong method (405), and a test checks
// them against proto/openapi.yaml.

#include <string>
#include <vector>

namespace dacrt::server {

enum class RouteId {
  upload_scene,
  list_scenes,
  get_scene,
  delete_scene,
  submit_job,
  list_jobs,
  get_job,
  cancel_job,
  job_image,
  job_statistics,
  job_preview,
  job_events,
  list_methods,
  health,
  metrics,
};

/// What a route reads as its request body, which decides the size limit checked before any byte is read.
enum class RouteBody {
  none,    ///< a body is ignored but still limited to ServiceLimits::max_body_bytes
  json,    ///< a JSON message, up to ServiceLimits::max_body_bytes
  upload,  ///< scene files, up to ServiceLimits::max_upload_bytes
};

struct HttpRoute {
  RouteId id;
  std::string method;         ///< GET, POST or DELETE (GET routes answer HEAD too, as httplib does)
  std::string path_template;  ///< as in openapi.yaml: "/v1/jobs/{id}/image.exr"
  RouteBody body = RouteBody::none;
  bool needs_auth = true;     ///< false only for GET /healthz

  /// The template as an anchored-by-use regex (std::regex_match): "{id}" becomes "([^/]+)", dots are literal.
  std::string path_regex() const;
};

/// Every route of the API, in the order of openapi.yaml.
const std::vector<HttpRoute>& http_routes();

struct RouteMatch {
  const HttpRoute* route = nullptr;  ///< the route for this method and path; null when none
  std::vector<std::string> allowed;  ///< with no route: the methods the path takes (empty: an unknown path)
};

/// The route for `method` and `path` (HEAD counts as GET). A known path with another method: route null and
/// `allowed` lists the path's methods (405); an unknown path: both empty (404).
RouteMatch match_route(const std::string& method, const std::string& path);

}  // namespace dacrt::server
