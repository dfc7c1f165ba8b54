#pragma once
// What a render writes, for dacrt-render and dacrt-server alike: the EXR (colour, optional AOV layers, dacrt/*
// metadata) and text files written atomically.

#include <string>

#include "image/image_io.h"
#include "render/renderer.h"

namespace dacrt::output {

/// The EXR header attributes in our "dacrt/" namespace (OpenEXR has no standard render-time attribute):
/// dacrt/method, dacrt/sceneHash, dacrt/scene, dacrt/seed (a string: seeds are 64-bit, EXR ints 32), dacrt/version,
/// dacrt/jobHash (output/job_hash.h) as strings; dacrt/spp (the job's), dacrt/bounces, dacrt/sampleBegin and
/// dacrt/sampleCount (the samples this image holds the mean of) as ints; dacrt/renderTimeSeconds as a float.
ImageMetadata render_metadata(const RenderSettings& settings, const std::string& scene_source,
                              const std::string& scene_hash, double render_seconds);

/// The attributes of one frame of an animation, as every surface writes them (dacrt-render --frames, the
/// service's frame jobs): dacrt/frame, dacrt/animationTime (seconds) and dacrt/animation ("0 'Walk'").
ImageMetadata frame_metadata(int frame, double animation_time, const std::string& animation_label);

/// Writes the colour image plus, when the result has them, the AOV layers albedo.R/G/B, N.X/Y/Z and Z.
void write_render_exr(const std::string& path, const RenderResult& result, const ImageMetadata& metadata);

/// Writes text to a temporary file in the same folder, then renames it over `path`, so a reader never sees a
/// half-written file. Throws std::runtime_error naming the file.
void write_text_file(const std::string& path, const std::string& text);

/// The program's version (the CMake project version).
std::string dacrt_version();

}  // namespace dacrt::output
