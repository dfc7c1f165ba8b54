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
  delete_job,
  cancel_job,
  requeue_job,
  job_image,
  job_statistics,
  job_preview,
  job_events,
  frame_image,
  frame_statistics,
  frame_preview,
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

  /// The template as an anchored-by-use regex (std::regex_match): "{id}" becomes "([^/:]+)", dots are literal.
  /// An id never holds a colon, so "/v1/jobs/{id}" does not match the custom methods "/v1/jobs/{id}:cancel".
  std::string path_regex() const;
};

/// Every route of the API, in the order of openapi.yaml.
const std::vector<HttpRoute>& http_routes();

struct RouteMatch {
  const HttpRoute* route = nullptr;  ///< the route for this method and path; null when none
  std::vector<std::string> allowed;  ///< with no route: the methods the path takes (empty: an unknown path)
  /// False when the path is known and none of its routes needs the token (/healthz): then any method on it is
  /// answered without one (a wrong method gets its 405, not a 401).
  bool needs_auth = true;
};

/// The route for `method` and `path` (HEAD counts as GET). A known path with another method: route null and
/// `allowed` lists the path's methods (405); an unknown path: both empty (404).
RouteMatch match_route(const std::string& method, const std::string& path);

/// Whether `method` has the form of an HTTP method (RFC 9110's token: letters, digits and !#$%&'*+-.^_`|~).
bool is_method_token(const std::string& method);

}  // namespace dacrt::server
