#pragma once
// The browser viewer's files (viewer/: index.html and its bundled script and style sheet), built by esbuild at
// build time and compiled into dacrt-server (the generated viewer_bundle.cpp; viewer_fallback.cpp where Node.js
// was missing at build time), so that the server reads no files of its own and the viewer works offline. Served
// at GET / and /viewer/<name> without a token: they hold no data, and the page asks for the token itself.

#include <string>
#include <string_view>
#include <vector>

namespace dacrt::server {

struct ViewerAsset {
  std::string_view path;          ///< "/" (index.html) or "/viewer/app.js"
  std::string_view content_type;  ///< "text/html; charset=utf-8", ...
  std::string_view body;
};

/// Every file of the viewer (generated at build time).
const std::vector<ViewerAsset>& viewer_assets();

/// The asset served at `path`, or null.
const ViewerAsset* find_viewer_asset(std::string_view path);

}  // namespace dacrt::server
