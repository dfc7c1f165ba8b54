// proto/openapi.yaml documents exactly the routes the HTTP server registers (http_routes(), from which
// http_server.cpp registers every handler): each route is a path + method in the document and each path + method
// of the document is a route.
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "server/http/http_routes.h"

namespace dacrt::server {
namespace {

/// "METHOD /path" for each operation under `paths:`: a path is a key indented by two spaces, its operations keys
/// indented by four (the layout of openapi.yaml; a test of this parser below keeps it honest).
std::set<std::string> documented_operations(const std::string& yaml) {
  std::set<std::string> operations;
  std::istringstream lines(yaml);
  std::string line, path;
  bool in_paths = false;
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') in_paths = line == "paths:";
    if (!in_paths) continue;
    if (line.starts_with("  /") && line.back() == ':') {
      path = line.substr(2, line.size() - 3);
    } else if (line.starts_with("    ") && !line.starts_with("     ") && !path.empty()) {
      const std::string key = line.substr(4, line.find(':') - 4);
      for (const char* method : {"get", "post", "put", "patch", "delete", "head", "options"}) {
        if (key == method) {
          std::string upper = key;
          for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
          operations.insert(upper + " " + path);
        }
      }
    }
  }
  return operations;
}

TEST(OpenApiRoutes, ParserReadsPathsAndTheirOperations) {
  const std::string yaml =
      "openapi: 3.0.3\npaths:\n  /a:\n    get:\n      summary: x\n    parameters:\n      - name: id\n"
      "  /b/{id}:\n    delete:\n      responses:\n        get: {}\ncomponents:\n  /c:\n    get:\n";
  EXPECT_EQ(documented_operations(yaml), (std::set<std::string>{"GET /a", "DELETE /b/{id}"}));
}

TEST(OpenApiRoutes, DocumentAndServerAgreeOnEveryRoute) {
  std::ifstream in(std::string(DACRT_SOURCE_DIR) + "/proto/openapi.yaml");
  ASSERT_TRUE(in) << "proto/openapi.yaml is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::set<std::string> documented = documented_operations(text.str());
  std::set<std::string> served;
  for (const HttpRoute& route : http_routes()) {
    EXPECT_TRUE(served.insert(route.method + " " + route.path_template).second) << "registered twice: "
                                                                                 << route.path_template;
  }
  for (const std::string& operation : served) EXPECT_TRUE(documented.count(operation)) << "undocumented: " << operation;
  for (const std::string& operation : documented) EXPECT_TRUE(served.count(operation)) << "not served: " << operation;
  EXPECT_EQ(served.size(), 20u);  // 17, and the three routes of a frame job's frames
}

}  // namespace
}  // namespace dacrt::server
