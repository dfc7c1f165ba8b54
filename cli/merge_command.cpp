#include "cli/merge_command.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "command_line/command_line_parser.h"
#include "image/image_io.h"
#include "output/render_merge.h"
#include "output/render_output.h"
#include "output/statistics_merge.h"

namespace dacrt::cli {
namespace {

constexpr const char* kUsage =
    "usage: dacrt-merge PART.exr... --out OUT.exr [--stats PART.json... --stats-out OUT.json] [--preview OUT.png]\n\n"
    "Merges the partial renders of one job (dacrt-render --sample-begin B --sample-count N) into the image of all\n"
    "its samples: the sample-count-weighted mean of the parts, which must tile the job's samples [0, spp) without\n"
    "overlap and come from the same scene, size, seed, bounces, method, camera and environment.";

void add_options(CLI::App& app, MergeOptions& o) {
  command_line::configure_app(app, kUsage, "");
  app.add_flag("-h,--help", o.help, "print this help and exit");
  app.add_flag("--version", o.version, "print the version and exit");
  app.add_option("PART", o.parts, "the parts' EXRs (dacrt-render --out), in any order");
  app.add_option("--out", o.out_path, "the merged EXR: the parts' dacrt/* metadata, samples [0, spp)");
  app.add_option("--stats", o.stats_paths, "the parts' statistics (dacrt-render --stats); repeat or list several");
  app.add_option("--stats-out", o.stats_out_path, "the merged statistics: counters and times summed");
  app.add_option("--preview", o.preview_path, "a tone-mapped sRGB PNG of the merged image");
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string merge_usage() {
  CLI::App app("", "dacrt-merge");
  MergeOptions defaults;
  add_options(app, defaults);
  return app.help();
}

MergeOptions parse_merge_options(const std::vector<std::string>& args) {
  MergeOptions o;
  CLI::App app("", "dacrt-merge");
  add_options(app, o);
  command_line::parse_arguments(app, args);
  command_line::refuse_repeats(app, {"PART", "--stats"});
  if (o.help || o.version) return o;
  if (o.parts.empty()) throw std::invalid_argument("PART: give the parts' EXRs to merge");
  if (o.out_path.empty() && o.preview_path.empty() && o.stats_out_path.empty()) {
    throw std::invalid_argument("nothing to write: give --out OUT.exr, --preview OUT.png or --stats-out OUT.json");
  }
  if (o.stats_out_path.empty() != o.stats_paths.empty()) {
    throw std::invalid_argument(o.stats_paths.empty() ? "--stats-out needs the parts' --stats"
                                                      : "--stats needs --stats-out (where the merged statistics go)");
  }
  if (!o.stats_paths.empty() && o.stats_paths.size() != o.parts.size()) {
    throw std::invalid_argument("--stats: " + std::to_string(o.stats_paths.size()) + " statistics files for " +
                                std::to_string(o.parts.size()) + " parts");
  }
  for (const std::string& part : o.parts) {
    for (const std::string* out : {&o.out_path, &o.stats_out_path, &o.preview_path}) {
      if (!out->empty() && std::filesystem::weakly_canonical(*out) == std::filesystem::weakly_canonical(part)) {
        throw std::invalid_argument("'" + *out + "' is both a part and an output");
      }
    }
  }
  return o;
}

std::string run_merge(const MergeOptions& o) {
  // Everything is read and checked before anything is written, so a refused merge leaves no output behind.
  const output::MergedRender merged = output::merge_render_parts(o.parts);
  std::string statistics;
  if (!o.stats_paths.empty()) {
    std::vector<std::pair<std::string, std::string>> reports;
    for (const std::string& path : o.stats_paths) reports.emplace_back(path, read_text(path));
    statistics = output::merge_statistics_reports(reports);
  }
  std::string written;
  const auto note = [&](const std::string& path) { written += (written.empty() ? "" : ", ") + path; };
  if (!o.out_path.empty()) {
    output::write_render_exr(o.out_path, merged.images, merged.metadata);
    note(o.out_path);
  }
  if (!o.preview_path.empty()) {
    write_png_preview(o.preview_path, merged.images.color);
    note(o.preview_path);
  }
  if (!o.stats_out_path.empty()) {
    output::write_text_file(o.stats_out_path, statistics);
    note(o.stats_out_path);
  }
  return written;
}

}  // namespace dacrt::cli
