#pragma once
// The dacrt/jobHash attribute: which job an image belongs to, whatever samples of it the image holds. Partial
// renders (RenderSettings::sample_begin/sample_count) merge only when their job hashes agree.

#include <string>

#include "render/render_settings.h"

namespace dacrt::output {

/// "sha256:" + 64 hex digits over the scene hash and every setting that changes the image: size, spp, bounces,
/// method, seed, camera (index or pose), environment (radiance, map path, auto) and whether AOVs are written.
/// The sample range, threads, wave size, DACRT parameters and the cancel flag are left out: they never change
/// the image (the range says which part of it a file holds).
std::string job_hash(const RenderSettings& settings, const std::string& scene_hash);

}  // namespace dacrt::output
