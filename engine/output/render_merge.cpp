#include "output/render_merge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "image/image_channels.h"

namespace dacrt::output {
namespace {

std::string range_text(int begin, int count) {
  return "[" + std::to_string(begin) + ", " + std::to_string(begin + count) + ")";
}

/// One part file: its channels and the attributes that say which job and which samples it holds.
struct Part {
  std::string path;
  ImageChannels channels;
  ImageMetadata metadata;
  int spp = 0, sample_begin = 0, sample_count = 0;
};

int required_int(const Part& part, const char* name) {
  const std::optional<int> value = part.metadata.find_int(name);
  if (!value) {
    throw MergeError(part.path + ": no " + name + " attribute (not a dacrt-render image, or one written before "
                     "sample ranges)");
  }
  return *value;
}

Part read_part(const std::string& path) {
  Part part;
  part.path = path;
  part.metadata = read_image_metadata(path);
  part.channels = read_image_channels(path);
  part.spp = required_int(part, "dacrt/spp");
  part.sample_begin = required_int(part, "dacrt/sampleBegin");
  part.sample_count = required_int(part, "dacrt/sampleCount");
  if (part.spp < 1 || part.sample_begin < 0 || part.sample_count < 1 || part.sample_begin > part.spp - part.sample_count) {
    throw MergeError(path + ": samples " + range_text(part.sample_begin, part.sample_count) + " of " +
                     std::to_string(part.spp) + " spp is not a range of the job");
  }
  for (const char* channel : {"R", "G", "B", "A"}) {
    if (std::find(part.channels.names.begin(), part.channels.names.end(), channel) == part.channels.names.end()) {
      throw MergeError(path + ": no " + std::string(channel) + " channel");
    }
  }
  return part;
}

/// The first difference between two parts' job: the attributes the issue of a job names, in that order, then
/// the size and channels, then the job hash that covers the rest.
void require_same_job(const Part& a, const Part& b) {
  auto differ = [&](const std::string& what, const std::string& in_a, const std::string& in_b) {
    throw MergeError(a.path + " and " + b.path + " are parts of different jobs: " + what + " is " + in_a + " in " +
                     a.path + ", " + in_b + " in " + b.path);
  };
  for (const char* name : {"dacrt/sceneHash", "dacrt/method", "dacrt/seed", "dacrt/animation"}) {
    const std::string x = a.metadata.find_string(name).value_or("(absent)");
    const std::string y = b.metadata.find_string(name).value_or("(absent)");
    if (x != y) differ(name, x, y);
  }
  for (const char* name : {"dacrt/bounces", "dacrt/spp", "dacrt/frame"}) {
    const std::optional<int> x = a.metadata.find_int(name), y = b.metadata.find_int(name);
    if (x != y) differ(name, x ? std::to_string(*x) : "(absent)", y ? std::to_string(*y) : "(absent)");
  }
  if (a.channels.width != b.channels.width || a.channels.height != b.channels.height) {
    differ("the size", std::to_string(a.channels.width) + "x" + std::to_string(a.channels.height),
           std::to_string(b.channels.width) + "x" + std::to_string(b.channels.height));
  }
  if (a.channels.names != b.channels.names) {
    auto list = [](const std::vector<std::string>& names) {
      std::string text;
      for (const std::string& n : names) text += (text.empty() ? "" : ",") + n;
      return text;
    };
    differ("the channel list", list(a.channels.names), list(b.channels.names));
  }
  const std::string x = a.metadata.find_string("dacrt/jobHash").value_or("(absent)");
  const std::string y = b.metadata.find_string("dacrt/jobHash").value_or("(absent)");
  if (x != y) differ("dacrt/jobHash (camera, environment or AOVs)", x, y);
}

}  // namespace

std::vector<size_t> order_sample_ranges(const std::vector<SampleRange>& ranges, int spp) {
  if (ranges.empty()) throw MergeError("no parts to merge");
  std::vector<size_t> order(ranges.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ranges[a].begin < ranges[b].begin; });
  int next = 0;  // the first sample not yet covered
  const SampleRange* previous = nullptr;
  for (size_t i : order) {
    const SampleRange& r = ranges[i];
    if (r.begin < next) {
      throw MergeError(previous->name + " (samples " + range_text(previous->begin, previous->count) + ") and " +
                       r.name + " (samples " + range_text(r.begin, r.count) + ") overlap");
    }
    if (r.begin > next) {
      throw MergeError("samples " + range_text(next, r.begin - next) + " of " + std::to_string(spp) +
                       " are in no part (the next part, " + r.name + ", starts at " + std::to_string(r.begin) + ")");
    }
    next = r.begin + r.count;
    previous = &r;
  }
  if (next < spp) {
    throw MergeError("samples " + range_text(next, spp - next) + " of " + std::to_string(spp) +
                     " are in no part (the last part, " + previous->name + ", ends at " + std::to_string(next) + ")");
  }
  if (next > spp) throw MergeError(previous->name + " ends at sample " + std::to_string(next) + ", past spp " + std::to_string(spp));
  return order;
}

MergedRender merge_render_parts(const std::vector<std::string>& paths) {
  std::vector<Part> parts;
  parts.reserve(paths.size());
  for (const std::string& path : paths) parts.push_back(read_part(path));
  if (parts.empty()) throw MergeError("no parts to merge");
  for (size_t i = 1; i < parts.size(); ++i) require_same_job(parts[0], parts[i]);
  std::vector<SampleRange> ranges;
  for (const Part& p : parts) ranges.push_back({p.path, p.sample_begin, p.sample_count});
  const std::vector<size_t> order = order_sample_ranges(ranges, parts[0].spp);

  const ImageChannels& layout = parts[0].channels;
  const size_t channels = layout.names.size();
  const size_t pixels = size_t(layout.width) * size_t(layout.height);
  const auto index_of = [&](const std::string& name) {
    const auto found = std::find(layout.names.begin(), layout.names.end(), name);
    return found == layout.names.end() ? channels : size_t(found - layout.names.begin());
  };
  const size_t alpha = index_of("A"), depth = index_of("Z");
  const double spp = double(parts[0].spp);
  std::vector<float> merged(channels * pixels);
  std::vector<double> sum(channels);
  for (size_t p = 0; p < pixels; ++p) {
    std::fill(sum.begin(), sum.end(), 0.0);
    double hits = 0.0;
    for (size_t i : order) {
      const float* v = parts[i].channels.values.data() + p * channels;
      const double n = double(parts[i].sample_count);
      // Alpha is the part's share of samples that hit: the count itself, exactly, below 2^24 samples.
      const double part_hits = std::nearbyint(double(v[alpha]) * n);
      hits += part_hits;
      for (size_t c = 0; c < channels; ++c) {
        if (c == alpha) continue;
        // Depth is a mean over the samples that hit; everything else a mean over all samples.
        if (c == depth) {
          if (part_hits > 0.0) sum[c] += double(v[c]) * part_hits;
        } else {
          sum[c] += double(v[c]) * n;
        }
      }
    }
    float* out = merged.data() + p * channels;
    for (size_t c = 0; c < channels; ++c) {
      if (c == alpha) {
        out[c] = float(hits / spp);
      } else if (c == depth) {
        out[c] = hits > 0.0 ? float(sum[c] / hits) : std::numeric_limits<float>::infinity();
      } else {
        out[c] = float(sum[c] / spp);
      }
    }
  }

  MergedRender result;
  const auto image_of = [&](const char* r, const char* g, const char* b) {
    const size_t ir = index_of(r), ig = index_of(g), ib = index_of(b);
    ImageRGBA image;
    if (ir == channels || ig == channels || ib == channels) return image;
    image = ImageRGBA(layout.width, layout.height);
    for (size_t p = 0; p < pixels; ++p) {
      const float* in = merged.data() + p * channels;
      float* px = image.pixels.data() + 4 * p;
      px[0] = in[ir], px[1] = in[ig], px[2] = in[ib], px[3] = in[alpha];
    }
    return image;
  };
  result.images.color = image_of("R", "G", "B");
  result.images.albedo = image_of("albedo.R", "albedo.G", "albedo.B");
  result.images.normal = image_of("N.X", "N.Y", "N.Z");
  if (depth != channels) {
    // As render() lays out its depth image: the distance in r, alpha in a (write_render_exr stores only r).
    result.images.depth = image_of("Z", "Z", "Z");
    for (size_t p = 0; p < pixels; ++p) result.images.depth.pixels[4 * p + 1] = result.images.depth.pixels[4 * p + 2] = 0.f;
  }

  result.metadata = parts[order[0]].metadata;
  float seconds = 0.f;
  for (const Part& part : parts) {
    for (const auto& [key, value] : part.metadata.floats)
      if (key == "dacrt/renderTimeSeconds") seconds += value;
  }
  for (auto& [key, value] : result.metadata.ints) {
    if (key == "dacrt/sampleBegin") value = 0;
    if (key == "dacrt/sampleCount") value = parts[0].spp;
  }
  for (auto& [key, value] : result.metadata.floats)
    if (key == "dacrt/renderTimeSeconds") value = seconds;
  result.metadata.ints.emplace_back("dacrt/mergedParts", int(parts.size()));
  return result;
}

}  // namespace dacrt::output
