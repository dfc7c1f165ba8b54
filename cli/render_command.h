#pragma once
// The two things dacrt-render does once its arguments are parsed: one render, or a sweep.

#include "cli/render_options.h"

namespace dacrt::cli {

/// Loads the scene, renders, writes the requested files and prints a summary on stdout. Returns the exit status.
/// Throws std::invalid_argument (an argument the scene or renderer rejects), SceneError, ImageError,
/// RenderCancelled and std::runtime_error; main turns them into messages and exit statuses.
int run_render(const RenderOptions& options);

/// --sweep: the reference (rendered, or read from --reference), the series, the table files.
int run_sweep_command(const RenderOptions& options);

}  // namespace dacrt::cli
