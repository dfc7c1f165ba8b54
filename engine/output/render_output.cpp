#include "output/render_output.h"

#include "output/job_hash.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace dacrt::output {

std::string dacrt_version() { return DACRT_VERSION; }

ImageMetadata render_metadata(const RenderSettings& settings, const std::string& scene_source,
                              const std::string& scene_hash, double render_seconds) {
  ImageMetadata m;
  m.strings = {
      {"dacrt/method", settings.method},
      {"dacrt/seed", std::to_string(settings.seed)},
      {"dacrt/sceneHash", scene_hash},
      {"dacrt/scene", scene_source},
      {"dacrt/version", dacrt_version()},
      {"dacrt/jobHash", job_hash(settings, scene_hash)},
  };
  m.ints = {{"dacrt/spp", settings.spp},
            {"dacrt/bounces", settings.bounces},
            {"dacrt/sampleBegin", settings.sample_begin},
            {"dacrt/sampleCount", settings.samples_taken()}};
  m.floats = {{"dacrt/renderTimeSeconds", float(render_seconds)}};
  return m;
}

ImageMetadata frame_metadata(int frame, double animation_time, const std::string& animation_label) {
  ImageMetadata m;
  m.ints = {{"dacrt/frame", frame}};
  m.floats = {{"dacrt/animationTime", float(animation_time)}};
  m.strings = {{"dacrt/animation", animation_label}};
  return m;
}

void write_render_exr(const std::string& path, const RenderResult& result, const ImageMetadata& metadata) {
  std::vector<ExrLayer> layers;
  const auto add_layer = [&](const char* name, std::vector<std::string> channels, const ImageRGBA& image) {
    if (image.pixels.empty()) return;  // AOVs were not asked for
    if (image.width != result.color.width || image.height != result.color.height) {
      throw ImageError(path + ": the " + std::string(*name ? name : "Z") + " layer is " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) + ", the image " +
                       std::to_string(result.color.width) + "x" + std::to_string(result.color.height));
    }
    layers.push_back(ExrLayer{name, std::move(channels), &image});
  };
  // The names EXR viewers (and Nuke, Blender) recognise: layer.channel, with Z for depth on its own.
  add_layer("albedo", {"R", "G", "B"}, result.albedo);
  add_layer("N", {"X", "Y", "Z"}, result.normal);
  add_layer("", {"Z"}, result.depth);
  write_exr(path, result.color, layers, metadata);
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("failed writing '" + path + "' (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error("cannot write '" + path + "': " + error.message());
  }
}

}  // namespace dacrt::output
