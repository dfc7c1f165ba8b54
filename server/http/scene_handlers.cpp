// POST /v1/scenes (one .glb as the body, or multipart/form-data with a .gltf and its files), GET /v1/scenes,
// GET|DELETE /v1/scenes/{id}.
#include <optional>

#include "server/core/scene_upload_check.h"
#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/proto_json.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {
namespace {

bool ends_with_ignoring_case(const std::string& text, const std::string& suffix) {
  if (text.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(text[text.size() - suffix.size() + i])) != suffix[i]) return false;
  }
  return true;
}

/// Upload file names become file names in the scene's folder: refused here already by the core's own rule
/// (plain names only), so that "../x", "a/b" or "C:\\x" name the part that carried them.
void check_upload_file_name(const std::string& name, const std::string& field) {
  if (!is_plain_file_name(name)) {
    throw ApiError(ErrorCode::invalid_argument,
                   field + ": " + quote_request_text(name) +
                       " is not a plain file name (1-255 bytes of UTF-8, no folders, no leading dot, no control "
                       "characters)",
                   field);
  }
}

std::vector<UploadedFile> read_multipart_files(const httplib::ContentReader& reader, uint64_t limit) {
  std::vector<UploadedFile> files;
  uint64_t total = 0;
  std::optional<ApiError> failure;
  const bool complete = reader(
      [&](const httplib::MultipartFormData& part) {
        try {
          if (part.filename.empty()) {
            throw ApiError(ErrorCode::invalid_argument,
                           "multipart part " + quote_request_text(part.name) +
                               " has no filename: every part is a file of the scene",
                           "filename");
          }
          check_upload_file_name(part.filename, "filename");
        } catch (const ApiError& error) {
          failure = error;
          return false;
        }
        files.push_back({part.filename, {}});
        return true;
      },
      [&](const char* data, size_t length) {
        total += length;
        if (total > limit) {
          failure = ApiError(ErrorCode::payload_too_large,
                             "the upload is over the limit of " + std::to_string(limit) + " bytes");
          return false;
        }
        files.back().bytes.append(data, length);
        return true;
      });
  if (failure) throw *failure;
  if (!complete) throw ApiError(ErrorCode::invalid_argument, "malformed multipart/form-data body");
  if (files.empty()) throw ApiError(ErrorCode::invalid_argument, "the multipart/form-data body has no file parts");
  return files;
}

}  // namespace

void handle_upload_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                         const httplib::ContentReader& reader) {
  const uint64_t limit = context.backend.config().limits.max_upload_bytes;
  const std::string type = media_type(request);
  std::vector<UploadedFile> files;
  if (type == "multipart/form-data") {
    check_query_parameters(request, {});
    files = read_multipart_files(reader, limit);
  } else if (type == "model/gltf-binary" || type == "application/octet-stream" || type == "model/gltf+json") {
    check_query_parameters(request, {"name"});
    const std::string suffix = type == "model/gltf+json" ? ".gltf" : ".glb";
    const std::string name = request.has_param("name") ? request.get_param_value("name") : "scene" + suffix;
    check_upload_file_name(name, "name");
    if (!ends_with_ignoring_case(name, suffix)) {
      throw ApiError(ErrorCode::invalid_argument,
                     "name: " + quote_request_text(name) + " must end in " + suffix + " for a " + type + " body", "name");
    }
    files.push_back({name, read_body(reader, limit)});
    if (files.back().bytes.empty()) throw ApiError(ErrorCode::invalid_argument, "the body is empty: no scene file");
  } else {
    throw ApiError(ErrorCode::unsupported_media,
                   "a scene upload is model/gltf-binary or application/octet-stream (one .glb), model/gltf+json "
                   "(one .gltf with embedded data) or multipart/form-data (a .gltf and its files), not " +
                       (type.empty() ? std::string("a body without Content-Type") : quote_request_text(type)));
  }
  const UploadResult result = context.backend.upload_scene(std::move(files));
  response.status = result.created ? 201 : 200;
  response.set_header("Location", "/v1/scenes/" + result.scene.id());
  response.set_content(to_json(result.scene), "application/json");
}

void handle_list_scenes(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  v1::ListScenesResponse list;
  for (v1::Scene& scene : context.backend.list_scenes()) *list.add_scenes() = std::move(scene);
  response.set_content(to_json(list), "application/json");
}

void handle_get_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  response.set_content(to_json(context.backend.get_scene(checked_scene_id(request))), "application/json");
}

void handle_delete_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  context.backend.delete_scene(checked_scene_id(request));
  response.status = 204;
}

}  // namespace dacrt::server
