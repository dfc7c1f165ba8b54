#pragma once
// The wavefront path tracer over DACRT ray streams: each bounce traces the stream of all live paths at once
// with the chosen method (closest hit), then all shadow rays of that bounce (any hit). Same scene, settings and
// seed give the same image bit for bit, for every method whose hits are identical (afra, ours, naive).

#include "image/image.h"
#include "render/cancellation.h"
#include "render/render_settings.h"
#include "render/render_statistics.h"
#include "scene/render_scene.h"

namespace dacrt {

struct RenderResult {
  ImageRGBA color;   ///< linear radiance, alpha = 1 where a camera ray hit geometry (else 0), averaged over spp
  ImageRGBA albedo;  ///< with settings.aovs: first-hit base colour (rgb), else empty; mean over all samples
                     ///< (misses count 0, like the colour at silhouettes); alpha as in color
  ImageRGBA normal;  ///< with settings.aovs: first-hit shading normal (xyz), world space, facing the camera;
                     ///< mean over all samples (not renormalised)
  ImageRGBA depth;   ///< with settings.aovs: first-hit distance in r (inf where nothing was hit), the mean over
                     ///< the samples that hit
  RenderStatistics statistics;
};

/// Throws std::invalid_argument for bad settings (naming the field), SceneError for an unusable scene,
/// RenderCancelled when `progress` returns false or once settings.cancel is raised (wherever the render is,
/// within a fraction of a second: cancellation.h).
RenderResult render(const RenderScene& scene, const RenderSettings& settings, const ProgressCallback& progress = {});

/// The camera render() looks through: settings.camera_pose, else the scene's camera settings.camera, else its
/// first camera, else frame_bounds() of its mesh. Public so that a caller can say where an automatic camera went.
/// Throws std::invalid_argument for a camera index the scene lacks, or for both an index and a pose.
CameraPose choose_camera(const RenderScene& scene, const RenderSettings& settings);

}  // namespace dacrt
