#include "server/core/scene_upload_check.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <set>

#include <nlohmann/json.hpp>

#include "server/core/api_error.h"
#include "server/core/message_text.h"
#include "server/core/upload_path.h"

namespace dacrt::server {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& message) {
  throw ApiError(ErrorCode::invalid_argument, message, field);
}

bool ends_with_ignoring_case(const std::string& text, const char* suffix) {
  const size_t n = std::strlen(suffix);
  if (text.size() < n) return false;
  return std::equal(text.end() - long(n), text.end(), suffix,
                    [](char a, char b) { return std::tolower(uint8_t(a)) == std::tolower(uint8_t(b)); });
}

bool is_scene_file_name(const std::string& name) {
  return ends_with_ignoring_case(name, ".glb") || ends_with_ignoring_case(name, ".gltf");
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// RFC 3986 percent-decoding (glTF 2.0 §3.3: URIs are references, "%20" is a space). A '+' is refused, not
/// decoded: tinygltf reads it as a space, output::scene_hash as '+', so a name with one would be hashed from one file
/// and loaded from another. A '%' without two hex digits is refused too.
std::string decode_uri(const std::string& uri, const std::string& field) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    const char c = uri[i];
    if (c == '+') {
      refuse(field, field + ": the URI " + quoted_for_message(uri) +
                        " contains '+', which glTF loaders read differently; write it as %2B (or a space as %20)");
    }
    if (c != '%') {
      out.push_back(c);
      continue;
    }
    const int high = i + 1 < uri.size() ? hex_value(uri[i + 1]) : -1;
    const int low = i + 2 < uri.size() ? hex_value(uri[i + 2]) : -1;
    if (high < 0 || low < 0) {
      refuse(field, field + ": the URI " + quoted_for_message(uri) + " has a '%' not followed by two hex digits");
    }
    out.push_back(char(high * 16 + low));
    i += 2;
  }
  return out;
}

/// The JSON of a .gltf, or of a .glb's first chunk read as tinygltf reads it (header, then a JSON chunk of the
/// declared length); null when it cannot be read.
nlohmann::json scene_json(const UploadedFile& file) {
  const std::string& bytes = file.bytes;
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (!glb) return nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (bytes.size() < 20) return nlohmann::json();
  uint32_t chunk_length = 0, chunk_type = 0;
  std::memcpy(&chunk_length, bytes.data() + 12, 4);  // GLB is little-endian, as is every machine we build for
  std::memcpy(&chunk_type, bytes.data() + 16, 4);
  if (chunk_type != 0x4E4F534Au || uint64_t(chunk_length) + 20 > bytes.size()) return nlohmann::json();
  const char* begin = bytes.data() + 20;
  return nlohmann::json::parse(begin, begin + chunk_length, nullptr, false);
}

}  // namespace

bool is_plain_file_name(const std::string& name) {
  if (name.empty() || name.size() > 255 || name.front() == '.') return false;
  for (const char c : name) {
    if (c == '/' || c == '\\' || uint8_t(c) < 0x20 || uint8_t(c) == 0x7f) return false;
  }
  return is_valid_utf8(name);
}

bool is_supported_data_uri(const std::string& uri) {
  // The media types tinygltf decodes; with any other, it would take the URI for a file name.
  static const char* const kPrefixes[] = {
      "data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,",
      "data:image/png;base64,",                "data:image/jpeg;base64,",
      "data:image/bmp;base64,",                "data:image/gif;base64,",
      "data:text/plain;base64,"};
  for (const char* prefix : kPrefixes) {
    if (uri.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

UploadPlan check_upload(const std::vector<UploadedFile>& files, UnusedFiles unused) {
  if (files.empty()) refuse("scene", "the upload has no files (expected one .glb, or one .gltf and its files)");
  UploadPlan plan;
  std::set<std::string> names;
  std::vector<size_t> scene_files;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& name = files[i].name;
    if (const std::string problem = upload_path_problem(name); !problem.empty()) {
      refuse(name, "the file name " + quoted_for_message(name) + " " + problem);
    }
    if (!names.insert(name).second) refuse(name, name + ": the upload contains this file twice");
    if (is_scene_file_name(name)) scene_files.push_back(i);
  }
  // "a" and "a/b.png" cannot both be written: one name would have to be a file and a folder.
  for (const std::string& name : names) {
    for (std::string folder = upload_path_folder(name); !folder.empty(); folder = upload_path_folder(folder)) {
      if (names.contains(folder)) {
        refuse(name, name + ": needs a folder named " + quoted_for_message(folder) +
                         ", but the upload also has a file of that name");
      }
    }
  }
  if (scene_files.empty()) {
    refuse("scene", "the upload has no scene file (a name ending in .glb or .gltf)");
  }
  if (scene_files.size() > 1) {
    refuse("scene", "the upload has " + std::to_string(scene_files.size()) + " scene files (" +
                        files[scene_files[0]].name + ", " + files[scene_files[1]].name +
                        (scene_files.size() > 2 ? ", ..." : "") + "); upload one scene at a time");
  }
  plan.scene_file = scene_files.front();
  const UploadedFile& scene = files[plan.scene_file];
  const std::string scene_folder = upload_path_folder(scene.name);
  const nlohmann::json doc = scene_json(scene);
  if (!doc.is_object()) {
    plan.json_readable = false;
    return plan;
  }
  std::set<std::string> used;
  for (const char* key : {"buffers", "images"}) {
    const bool is_buffer = std::strcmp(key, "buffers") == 0;
    const auto list = doc.find(key);
    if (list == doc.end() || !list->is_array()) continue;
    for (size_t i = 0; i < list->size(); ++i) {
      const nlohmann::json& item = (*list)[i];
      if (!item.is_object()) continue;
      const auto uri_member = item.find("uri");
      if (uri_member == item.end() || !uri_member->is_string()) continue;  // the loader refuses what it needs
      const std::string uri = uri_member->get<std::string>();
      const std::string field = std::string(key) + "[" + std::to_string(i) + "].uri";
      if (uri.rfind("data:", 0) == 0) {
        if (!is_supported_data_uri(uri)) {
          refuse(field, scene.name + ": " + field + " is a data: URI of a media type glTF loaders do not decode " +
                            "(expected data:application/octet-stream;base64, or an image type)");
        }
        continue;
      }
      const std::string relative = decode_uri(uri, field);
      if (const std::string problem = upload_path_problem(relative); !problem.empty()) {
        refuse(field, scene.name + ": " + field + " " + quoted_for_message(uri) + " " + problem +
                          " (a URI must be a data: URI or the relative path of a file sent with the scene, below "
                          "its folder)");
      }
      const std::string name = join_upload_path(scene_folder, relative);
      if (!names.contains(name)) {
        // A missing texture is the loader's warning; a scene without its geometry cannot be rendered.
        if (!is_buffer) continue;
        refuse(field, scene.name + ": " + field + " " + quoted_for_message(uri) +
                          " is not one of the uploaded files (a buffer must be sent with the scene" +
                          (scene_folder.empty() ? "" : ", relative to its folder " + quoted_for_message(scene_folder)) +
                          ")");
      }
      if (name != scene.name && used.insert(name).second) plan.referenced.push_back(name);
    }
  }
  for (const UploadedFile& file : files) {
    if (&file == &scene || used.contains(file.name)) continue;
    if (unused == UnusedFiles::leave_out) {
      plan.unused.push_back(file.name);
      continue;
    }
    refuse("scene", file.name + ": uploaded with " + scene.name + " but not named by it (every file sent must be " +
                        "one of its buffers or images)");
  }
  return plan;
}

}  // namespace dacrt::server
