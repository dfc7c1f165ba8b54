// POST /v1/scenes (one .glb or one archive as the body, or multipart/form-data with a .gltf and its files in
// their folders, or one archive), GET /v1/scenes, GET|DELETE /v1/scenes/{id}.
#include <optional>

#include "server/core/scene_archive.h"
#include "server/core/scene_name.h"
#include "server/core/scene_upload_check.h"
#include "server/core/upload_path.h"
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

/// Upload file names become paths in the scene's folder: refused here already by the core's own rule
/// (upload_path.h), so that "../x", "/x" or "C:\\x" name the part that carried them.
void check_upload_file_name(const std::string& name, const std::string& field) {
  if (const std::string problem = upload_path_problem(name); !problem.empty()) {
    throw ApiError(ErrorCode::invalid_argument, field + ": " + quote_request_text(name) + " " + problem, field);
  }
}

/// The multipart form's parts: files (each part with a filename, which may hold folders: "textures/a.png") and
/// at most one field without a filename, `name`, the scene's name.
struct MultipartUpload {
  std::vector<UploadedFile> files;
  std::optional<std::string> name;
};

MultipartUpload read_multipart_upload(const httplib::ContentReader& reader, uint64_t limit, uint64_t max_files) {
  MultipartUpload upload;
  std::string* target = nullptr;  // where the current part's bytes go
  std::string file_name;
  bool in_name_field = false;
  uint64_t total = 0;
  std::optional<ApiError> failure;
  const bool complete = reader(
      [&](const httplib::MultipartFormData& part) {
        try {
          if (part.name == "name" && part.filename.empty()) {
            if (upload.name) {
              throw ApiError(ErrorCode::invalid_argument, "name: the form has more than one field 'name'", "name");
            }
            upload.name.emplace();
            target = &*upload.name;
            in_name_field = true;
            return true;
          }
          // Every other part is a file of the scene, stored under its filename, or, for a part sent without
          // one (curl -F 'textures/a.png=<a.png'), under its part name: either way a relative path whose
          // components are plain names.
          file_name = part.filename.empty() ? part.name : part.filename;
          check_upload_file_name(file_name, "filename");
          if (upload.files.size() >= max_files) {
            throw ApiError(ErrorCode::payload_too_large, "the upload has more than " + std::to_string(max_files) +
                                                             " files, this server's limit (--max-upload-files)");
          }
        } catch (const ApiError& error) {
          failure = error;
          return false;
        }
        upload.files.push_back({file_name, {}});
        target = &upload.files.back().bytes;
        in_name_field = false;
        return true;
      },
      [&](const char* data, size_t length) {
        total += length;
        if (total > limit) {
          failure = ApiError(ErrorCode::payload_too_large,
                             "the upload is over the limit of " + std::to_string(limit) + " bytes");
          return false;
        }
        if (in_name_field && target->size() + length > kMaxSceneNameBytes) {
          failure = ApiError(ErrorCode::invalid_argument,
                             "name: the form field is longer than " + std::to_string(kMaxSceneNameBytes) + " bytes",
                             "name");
          return false;
        }
        target->append(data, length);
        return true;
      });
  if (failure) throw *failure;
  if (!complete) throw ApiError(ErrorCode::invalid_argument, "malformed multipart/form-data body");
  if (upload.files.empty()) throw ApiError(ErrorCode::invalid_argument, "the multipart/form-data body has no file parts");
  return upload;
}

/// The file a single-file body is stored as: `?name=` where it is a plain file name with the format's suffix,
/// else "scene" + the suffix.
std::string body_file_name(const std::optional<std::string>& name, const std::string& suffix) {
  if (name && ends_with_ignoring_case(*name, suffix) && is_plain_file_name(*name)) return *name;
  return "scene" + suffix;
}

/// The archive suffix a body's media type (or, for application/octet-stream, its ?name=) stands for; empty for
/// a glTF body.
std::string archive_suffix(const std::string& type, const std::optional<std::string>& name) {
  if (type == "application/zip") return ".zip";
  if (type == "application/x-tar") return ".tar";
  if (type == "application/gzip") return ".tar.gz";
  if (type == "application/octet-stream" && name && is_scene_archive_name(*name)) {
    for (const char* suffix : {".zip", ".tar.gz", ".tgz", ".tar"}) {
      if (ends_with_ignoring_case(*name, suffix)) return suffix;
    }
  }
  return {};
}

}  // namespace

void handle_upload_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                         const httplib::ContentReader& reader) {
  const uint64_t limit = context.backend.config().limits.max_upload_bytes;
  const std::string type = media_type(request);
  check_query_parameters(request, {"name"});
  std::optional<std::string> name;
  if (request.has_param("name")) {
    name = request.get_param_value("name");
    // Checked before the body is read (the core checks it again), so a bad name costs no upload.
    if (const std::string problem = scene_name_problem(*name); !problem.empty()) {
      throw ApiError(ErrorCode::invalid_argument, "name: " + quote_request_text(*name) + " " + problem, "name");
    }
  }
  std::vector<UploadedFile> files;
  if (type == "multipart/form-data") {
    MultipartUpload upload =
        read_multipart_upload(reader, limit, context.backend.config().limits.max_upload_files);
    if (upload.name && name) {
      throw ApiError(ErrorCode::invalid_argument,
                     "name: given both as ?name= and as the form field 'name'; give it once", "name");
    }
    if (upload.name) name = std::move(upload.name);
    files = std::move(upload.files);
  } else if (type == "model/gltf-binary" || type == "application/octet-stream" || type == "model/gltf+json" ||
             type == "application/zip" || type == "application/x-tar" || type == "application/gzip") {
    const std::string archive = archive_suffix(type, name);
    const std::string suffix = !archive.empty() ? archive : type == "model/gltf+json" ? ".gltf" : ".glb";
    files.push_back({body_file_name(name, suffix), read_body(reader, limit)});
    if (files.back().bytes.empty()) throw ApiError(ErrorCode::invalid_argument, "the body is empty: no scene file");
  } else {
    throw ApiError(ErrorCode::unsupported_media,
                   "a scene upload is model/gltf-binary or application/octet-stream (one .glb), model/gltf+json "
                   "(one .gltf with embedded data), application/zip, application/x-tar or application/gzip (one "
                   "archive of a scene's files; or application/octet-stream with ?name=x.zip) or "
                   "multipart/form-data (a .gltf and its files, or one archive), not " +
                       (type.empty() ? std::string("a body without Content-Type") : quote_request_text(type)));
  }
  if (name && name->empty()) throw ApiError(ErrorCode::invalid_argument, "name: the form field is empty", "name");
  const UploadResult result = context.backend.upload_scene(std::move(files), name.value_or(""));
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
