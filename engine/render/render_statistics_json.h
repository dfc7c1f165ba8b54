#pragma once
// The statistics of one render as JSON text: the job, the method's DACRT options, the scene summary with the
// effect decisions, per-bounce ray counts and costs, totals and (optionally) the error against a reference.
// The schema is documented in the README ("dacrt-render statistics"); nlohmann-json stays out of this header.

#include <optional>
#include <string>

#include "image/image_io.h"
#include "render/render_settings.h"
#include "render/renderer.h"
#include "scene/render_scene.h"

namespace dacrt {

/// Version of the report's layout; raised whenever a field is renamed or removed (adding fields keeps it).
inline constexpr int kRenderReportSchemaVersion = 1;

/// The report as pretty-printed JSON (2-space indent, trailing newline). Non-finite numbers (a PSNR of identical
/// images) are written as null, as JSON has no infinity; invalid UTF-8 in names is replaced, never thrown on.
std::string render_report_json(const RenderScene& scene, const RenderSettings& settings, const RenderResult& result,
                               const std::optional<ImageDifference>& vs_reference = std::nullopt);

/// The DACRT parameters a method actually runs with: settings.dacrt with the mechanism switches the method's name
/// implies (as make_tracer sets them). Empty for methods that take no DACRT options (embree, naive).
std::optional<DacrtConfig> effective_dacrt_config(const RenderSettings& settings);

}  // namespace dacrt
