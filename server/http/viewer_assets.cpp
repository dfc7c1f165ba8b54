#include "server/http/viewer_assets.h"

namespace dacrt::server {

const ViewerAsset* find_viewer_asset(std::string_view path) {
  for (const ViewerAsset& asset : viewer_assets()) {
    if (asset.path == path) return &asset;
  }
  return nullptr;
}

}  // namespace dacrt::server
