#pragma once
// A job's preview made again from its EXR with another view transform and exposure: what HTTP's
// preview.png?view=&exposure= and gRPC's GetImage (kind PREVIEW_PNG, view, exposure) answer. The stored preview
// (standard view, exposure 0) is served as it is when neither is given.

#include <string>

#include "image/image.h"
#include "server/core/backend.h"

namespace dacrt::server {

/// PNG bytes of `exr` through the view transform named `view` ("standard", "filmic", "reinhard"; "" = standard)
/// at `exposure_stops`. ApiError invalid_argument naming "view" or "exposure" (finite, within [-64, 64]).
/// `layer`: "" or "color" the image; "albedo", "normal" or "depth" one of the AOV layers of a job rendered with
/// aovs: true (aov_preview_image), else ApiError invalid_argument naming "layer".
std::string preview_png_of(const OutputFile& exr, const std::string& view, double exposure_stops,
                           const std::string& layer = "");

/// An AOV layer of the EXR at `path` as an image for the preview: albedo as it is; a normal n as (n + 1) / 2 and
/// depth as 1 - 0.9 z / (the largest finite z), both so that the PNG holds those values (the sRGB curve undone); a
/// pixel with no hit (infinite depth) black. ApiError invalid_argument naming "layer" for another name or a file
/// without the layer.
ImageRGBA aov_preview_image(const std::string& path, const std::string& layer);

}  // namespace dacrt::server
