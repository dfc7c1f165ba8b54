// The viewer of a dacrt-server built without Node.js and npm (CMake found no npm): one page that says so. With
// them, viewer/build.mjs generates the real viewer_bundle.cpp in its place.
#include "server/http/viewer_assets.h"

namespace dacrt::server {

const std::vector<ViewerAsset>& viewer_assets() {
  static const std::vector<ViewerAsset> assets{
      {"/", "text/html; charset=utf-8",
       "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>dacrt viewer</title></head><body>"
       "<h1>dacrt viewer: not built</h1><p>This dacrt-server was built without Node.js and npm, so its browser "
       "viewer was left out. Install them (<code>apt-get install nodejs npm</code>, as "
       "<code>scripts/install_dependencies.sh</code> does) and build again. The API at <code>/v1/</code> works "
       "as usual.</p></body></html>"},
  };
  return assets;
}

}  // namespace dacrt::server
