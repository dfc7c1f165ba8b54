#include "server/http/http_routes.h"

#include <regex>

namespace dacrt::server {

std::string HttpRoute::path_regex() const {
  std::string pattern;
  for (size_t i = 0; i < path_template.size(); ++i) {
    const char c = path_template[i];
    if (c == '{') {
      const size_t close = path_template.find('}', i);
      pattern += "([^/:]+)";
      i = close;
    } else if (std::string_view(".+*?^$()[]|\\").find(c) != std::string_view::npos) {
      pattern += '\\';
      pattern += c;
    } else {
      pattern += c;
    }
  }
  return pattern;
}

const std::vector<HttpRoute>& http_routes() {
  static const std::vector<HttpRoute> routes{
      {RouteId::upload_scene, "POST", "/v1/scenes", RouteBody::upload},
      {RouteId::list_scenes, "GET", "/v1/scenes"},
      {RouteId::get_scene, "GET", "/v1/scenes/{id}"},
      {RouteId::delete_scene, "DELETE", "/v1/scenes/{id}"},
      {RouteId::submit_job, "POST", "/v1/jobs", RouteBody::json},
      {RouteId::list_jobs, "GET", "/v1/jobs"},
      {RouteId::get_job, "GET", "/v1/jobs/{id}"},
      {RouteId::delete_job, "DELETE", "/v1/jobs/{id}"},
      {RouteId::cancel_job, "POST", "/v1/jobs/{id}:cancel"},
      {RouteId::requeue_job, "POST", "/v1/jobs/{id}:requeue"},
      {RouteId::job_image, "GET", "/v1/jobs/{id}/image.exr"},
      {RouteId::job_statistics, "GET", "/v1/jobs/{id}/stats.json"},
      {RouteId::job_preview, "GET", "/v1/jobs/{id}/preview.png"},
      {RouteId::job_events, "GET", "/v1/jobs/{id}/events"},
      {RouteId::frame_image, "GET", "/v1/jobs/{id}/frames/{frame}/image.exr"},
      {RouteId::frame_statistics, "GET", "/v1/jobs/{id}/frames/{frame}/stats.json"},
      {RouteId::frame_preview, "GET", "/v1/jobs/{id}/frames/{frame}/preview.png"},
      {RouteId::list_methods, "GET", "/v1/methods"},
      {RouteId::health, "GET", "/healthz", RouteBody::none, false},
      {RouteId::metrics, "GET", "/metrics"},
  };
  return routes;
}

RouteMatch match_route(const std::string& method, const std::string& path) {
  // Compiled once: the table is fixed for the life of the process.
  static const std::vector<std::regex> patterns = [] {
    std::vector<std::regex> compiled;
    for (const HttpRoute& route : http_routes()) compiled.emplace_back(route.path_regex());
    return compiled;
  }();
  const std::string& wanted = method == "HEAD" ? std::string("GET") : method;
  RouteMatch match;
  const auto& routes = http_routes();
  bool known = false, any_needs_auth = false;
  for (size_t i = 0; i < routes.size(); ++i) {
    if (!std::regex_match(path, patterns[i])) continue;
    known = true;
    any_needs_auth = any_needs_auth || routes[i].needs_auth;
    match.allowed.push_back(routes[i].method);
    if (routes[i].method == wanted) match.route = &routes[i];
  }
  if (match.route) match.allowed.clear();
  match.needs_auth = !known || any_needs_auth;
  return match;
}

bool is_method_token(const std::string& method) {
  if (method.empty()) return false;
  for (const char c : method) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && std::string_view("!#$%&'*+-.^_`|~").find(c) == std::string_view::npos) return false;
  }
  return true;
}

}  // namespace dacrt::server
