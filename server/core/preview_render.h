#pragma once
// A job's preview made again from its EXR with another view transform and exposure: what HTTP's
// preview.png?view=&exposure= and gRPC's GetImage (kind PREVIEW_PNG, view, exposure) answer. The stored preview
// (standard view, exposure 0) is served as it is when neither is given.

#include <string>

#include "server/core/backend.h"

namespace dacrt::server {

/// PNG bytes of `exr` through the view transform named `view` ("standard", "filmic", "reinhard"; "" = standard)
/// at `exposure_stops`. ApiError invalid_argument naming "view" or "exposure" (finite, within [-64, 64]).
std::string preview_png_of(const OutputFile& exr, const std::string& view, double exposure_stops);

}  // namespace dacrt::server
