#include "server/core/scene_store.h"

#include <algorithm>
#include <fstream>
#include <new>
#include <set>

#include "output/scene_hash.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_render_scene_loader.h"
#include "server/core/api_error.h"
#include "server/core/durable_file.h"
#include "server/core/ids.h"
#include "server/core/message_text.h"
#include "server/core/proto_json.h"
#include "server/core/rfc3339_time.h"
#include "server/core/scene_archive.h"
#include "server/core/scene_description.h"
#include "server/core/scene_name.h"
#include "server/core/scene_upload_check.h"
#include "server/core/upload_path.h"

namespace dacrt::server {
namespace {

constexpr const char* kSceneRecord = "scene.json";

/// A folder under uploads/ that is removed with its files unless it was moved away.
class StagingFolder {
 public:
  explicit StagingFolder(const std::filesystem::path& uploads) : path_(uploads / random_hex(32)) {
    std::error_code error;
    if (!std::filesystem::create_directories(path_, error)) {
      throw ApiError(ErrorCode::internal, "cannot create the upload folder '" + path_.string() + "': " +
                                              (error ? error.message() : "it exists"));
    }
  }
  ~StagingFolder() {
    if (path_.empty()) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void released() { path_.clear(); }

 private:
  std::filesystem::path path_;
};

void write_plain_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) throw ApiError(ErrorCode::internal, "cannot write the uploaded file '" + path.string() + "'");
}

std::string strip_hash_prefix(const std::string& hash) {
  constexpr std::string_view prefix = "sha256:";
  return hash.starts_with(prefix) ? hash.substr(prefix.size()) : hash;
}

/// One warning for the archive's files that were not stored, naming the first few. (Not by the archive's name:
/// a body upload's is the server's default, which the client never saw.)
std::string left_out_warning(const std::vector<std::string>& left_out) {
  constexpr size_t kNamed = 5;
  std::string names;
  for (size_t i = 0; i < left_out.size() && i < kNamed; ++i) names += (i == 0 ? "" : ", ") + left_out[i];
  if (left_out.size() > kNamed) names += " and " + std::to_string(left_out.size() - kNamed) + " more";
  const bool one = left_out.size() == 1;
  return as_valid_utf8(std::to_string(left_out.size()) + (one ? " file" : " files") + " of the archive " +
                       (one ? "is" : "are") + " not named by the scene and " + (one ? "was" : "were") +
                       " not stored: " + names);
}

uint64_t total_bytes(const std::vector<UploadedFile>& files) {
  uint64_t total = 0;
  for (const UploadedFile& f : files) total += f.bytes.size();
  return total;
}

}  // namespace

SceneStore::SceneStore(std::filesystem::path scenes_folder, std::filesystem::path uploads_folder, int cache_capacity,
                       ServiceLimits limits)
    : scenes_folder_(std::move(scenes_folder)),
      uploads_folder_(std::move(uploads_folder)),
      cache_capacity_(size_t(std::max(0, cache_capacity))),
      limits_(limits) {
  RenderScene cornell = make_cornell_box();
  cornell_hash_ = output::scene_hash(kBuiltinSceneId, cornell);
  SceneIdentity identity{kBuiltinSceneId, kBuiltinSceneId, "", true, 0, rfc3339_now()};
  scenes_[kBuiltinSceneId] = Stored{describe_scene(cornell, identity), {}};
  cornell_ = std::make_shared<const RenderScene>(std::move(cornell));
  read_stored_scenes();
}

void SceneStore::read_stored_scenes() {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_folder_, error)) {
    const std::string id = entry.path().filename().string();
    // Only folders named as upload ids are scenes; anything else was not written by the server.
    if (!entry.is_directory() || !is_lower_hex(id, 64)) continue;
    v1::Scene scene;
    std::string reason;
    const std::filesystem::path record = entry.path() / kSceneRecord;
    if (!std::filesystem::exists(record) || !parse_record_json(read_whole_file(record), &scene, &reason) ||
        scene.id() != id) {
      continue;  // not a scene the server stored (an upload is renamed here only with its record)
    }
    scenes_[id] = Stored{std::move(scene), entry.path()};
  }
  if (error) {
    throw ApiError(ErrorCode::internal, "cannot read the scene folder '" + scenes_folder_.string() + "': " +
                                            error.message());
  }
}

TextureLimits SceneStore::texture_limits() const {
  return TextureLimits{limits_.max_texture_pixels, limits_.max_texture_bytes};
}

RenderSceneOptions SceneStore::scene_options() const {
  RenderSceneOptions options;
  options.textures = texture_limits();
  return options;
}

UploadResult SceneStore::upload(std::vector<UploadedFile> files, const std::string& client_name) {
  if (!client_name.empty()) {
    if (const std::string problem = scene_name_problem(client_name); !problem.empty()) {
      throw ApiError(ErrorCode::invalid_argument, "name: " + quoted_for_message(client_name) + " " + problem, "name");
    }
  }
  const uint64_t sent = total_bytes(files);
  if (sent > limits_.max_upload_bytes) {
    throw ApiError(ErrorCode::payload_too_large, "the upload is " + std::to_string(sent) +
                                                     " bytes; this server takes at most " +
                                                     std::to_string(limits_.max_upload_bytes));
  }
  if (files.size() > limits_.max_upload_files) {
    throw ApiError(ErrorCode::payload_too_large, "the upload has " + std::to_string(files.size()) +
                                                     " files; this server takes at most " +
                                                     std::to_string(limits_.max_upload_files) +
                                                     " (--max-upload-files)");
  }
  // An archive is unpacked into the files it holds, which are then checked like files sent one by one, except
  // that its files the scene does not name (a license, a preview) are left out instead of refused.
  std::string archive_name;
  std::vector<std::string> left_out;
  for (const UploadedFile& file : files) {
    if (!is_scene_archive_name(file.name)) continue;
    if (files.size() > 1) {
      throw ApiError(ErrorCode::invalid_argument,
                     file.name + ": an archive must be the only file of its upload (send it alone, or send its "
                                 "files unpacked)",
                     file.name);
    }
    if (const std::string problem = upload_path_problem(file.name); !problem.empty()) {
      throw ApiError(ErrorCode::invalid_argument, "the file name " + quoted_for_message(file.name) + " " + problem,
                     file.name);
    }
  }
  if (files.size() == 1 && is_scene_archive_name(files.front().name)) {
    archive_name = files.front().name;
    UnpackedArchive unpacked =
        unpack_scene_archive(files.front(), ArchiveLimits{limits_.max_upload_bytes, limits_.max_upload_files});
    if (unpacked.files.empty()) {
      throw ApiError(ErrorCode::invalid_argument, archive_name + ": the archive holds no files", "scene");
    }
    files = std::move(unpacked.files);
    left_out = std::move(unpacked.left_out);
  }
  const auto refuse_reserved = [&] {
    for (const UploadedFile& file : files) {
      if (file.name == kSceneRecord) {
        throw ApiError(ErrorCode::invalid_argument,
                       std::string(kSceneRecord) + ": this name is reserved for the server's record of the scene",
                       file.name);
      }
    }
  };
  if (archive_name.empty()) refuse_reserved();
  const UploadPlan plan = check_upload(files, archive_name.empty() ? UnusedFiles::refuse : UnusedFiles::leave_out);
  const std::string scene_path = files[plan.scene_file].name;
  if (!plan.unused.empty()) {
    const std::set<std::string> unused(plan.unused.begin(), plan.unused.end());
    std::erase_if(files, [&](const UploadedFile& file) { return unused.contains(file.name); });
    left_out.insert(left_out.begin(), plan.unused.begin(), plan.unused.end());  // the telling ones first
  }
  refuse_reserved();
  const uint64_t bytes = total_bytes(files);

  StagingFolder staging(uploads_folder_);
  for (const UploadedFile& file : files) {
    const std::filesystem::path path = staging.path() / file.name;
    if (file.name.find('/') != std::string::npos) std::filesystem::create_directories(path.parent_path());
    write_plain_file(path, file.bytes);
  }
  const std::filesystem::path scene_file = staging.path() / scene_path;
  RenderScene scene;
  try {
    scene = load_render_scene(scene_file.string(), scene_options());
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw ApiError(ErrorCode::invalid_argument, without_folder(e.what(), staging.path()), scene_path);
  }
  if (!plan.json_readable) {
    // The loader read what the URI check could not: refuse rather than trust URIs nobody checked.
    throw ApiError(ErrorCode::invalid_argument, scene_path + ": the glTF JSON could not be read to check its URIs",
                   scene_path);
  }
  for (std::string& warning : scene.warnings) warning = without_folder(warning, staging.path());
  if (!left_out.empty()) scene.warnings.push_back(left_out_warning(left_out));
  scene.source = scene_path;  // what the EXR's dacrt/scene says: the client's path, not a server path
  const std::string id = strip_hash_prefix(output::scene_hash(scene_file.string(), scene));
  const std::string name = client_name.empty() ? default_scene_name(archive_name, scene_path) : client_name;

  std::lock_guard lock(mutex_);
  if (const auto found = scenes_.find(id); found != scenes_.end()) return {found->second.scene, false};
  if (scenes_.size() - 1 >= size_t(std::max(0, limits_.max_scenes))) {
    throw ApiError(ErrorCode::conflict, "this server already stores " + std::to_string(scenes_.size() - 1) +
                                            " uploaded scenes, its limit; delete some first");
  }
  const v1::Scene description =
      describe_scene(scene, SceneIdentity{id, name, scene_path, false, bytes, rfc3339_now()});
  write_file_durably(staging.path() / kSceneRecord, record_json(description));
  std::set<std::filesystem::path> folders;
  for (const UploadedFile& file : files) {
    sync_file(staging.path() / file.name);
    for (std::string folder = upload_path_folder(file.name); !folder.empty(); folder = upload_path_folder(folder)) {
      folders.insert(staging.path() / folder);
    }
  }
  for (const std::filesystem::path& folder : folders) sync_directory(folder);
  const std::filesystem::path folder = scenes_folder_ / id;
  std::error_code error;
  if (std::filesystem::exists(folder, error)) {
    // A folder without a readable record (skipped at start): not a scene, and in the way of this one.
    std::filesystem::rename(folder, uploads_folder_ / ("deleted-" + random_hex(16)), error);
  }
  std::filesystem::rename(staging.path(), folder, error);
  if (error) {
    throw ApiError(ErrorCode::internal, "cannot store the scene in '" + folder.string() + "': " + error.message());
  }
  staging.released();
  sync_directory(scenes_folder_);
  sync_directory(uploads_folder_);
  scenes_[id] = Stored{description, folder};
  remember(id, std::make_shared<const RenderScene>(std::move(scene)));
  return {description, true};
}

std::optional<v1::Scene> SceneStore::find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const auto found = scenes_.find(id);
  if (found == scenes_.end()) return std::nullopt;
  return found->second.scene;
}

v1::Scene SceneStore::get(const std::string& id) const {
  std::optional<v1::Scene> scene = find(id);
  if (!scene) throw ApiError(ErrorCode::not_found, "no scene with the id '" + id + "'", "id");
  return *scene;
}

std::vector<v1::Scene> SceneStore::list() const {
  std::vector<v1::Scene> out;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, stored] : scenes_) out.push_back(stored.scene);
  }
  std::stable_sort(out.begin(), out.end(), [](const v1::Scene& a, const v1::Scene& b) {
    if (a.builtin() != b.builtin()) return a.builtin();
    if (a.created_at() != b.created_at()) return a.created_at() < b.created_at();
    return a.id() < b.id();
  });
  return out;
}

size_t SceneStore::count() const {
  std::lock_guard lock(mutex_);
  return scenes_.size();
}

void SceneStore::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto found = scenes_.find(id);
  if (found == scenes_.end()) throw ApiError(ErrorCode::not_found, "no scene with the id '" + id + "'", "id");
  if (found->second.scene.builtin()) {
    throw ApiError(ErrorCode::conflict, "the scene '" + id + "' is built into the server and cannot be deleted", "id");
  }
  // Moved out of scenes/ in one step first, so a crash during the removal leaves no half scene there (uploads/
  // is emptied at start).
  const std::filesystem::path doomed = uploads_folder_ / ("deleted-" + random_hex(16));
  std::error_code error;
  std::filesystem::rename(found->second.folder, doomed, error);
  if (error) {
    throw ApiError(ErrorCode::internal, "cannot delete the scene folder '" + found->second.folder.string() +
                                            "': " + error.message());
  }
  sync_directory(scenes_folder_);
  scenes_.erase(found);
  cache_.remove_if([&](const auto& item) { return item.first == id; });
  animations_.erase(id);
  std::filesystem::remove_all(doomed, error);  // already gone from the service; a failure only leaves garbage
}

std::shared_ptr<const RenderScene> SceneStore::cached(const std::string& id) {
  if (id == kBuiltinSceneId) return cornell_;
  for (auto it = cache_.begin(); it != cache_.end(); ++it) {
    if (it->first != id) continue;
    cache_.splice(cache_.begin(), cache_, it);
    return cache_.front().second;
  }
  return nullptr;
}

void SceneStore::remember(const std::string& id, std::shared_ptr<const RenderScene> scene) {
  if (cache_capacity_ == 0) return;
  cache_.remove_if([&](const auto& item) { return item.first == id; });
  cache_.emplace_front(id, std::move(scene));
  while (cache_.size() > cache_capacity_) cache_.pop_back();
}

SceneStore::Located SceneStore::locate(const std::string& id) const {
  const auto found = scenes_.find(id);
  if (found == scenes_.end()) {
    throw ApiError(ErrorCode::not_found, "the scene '" + id + "' no longer exists (it was deleted)", "sceneId");
  }
  // Records written before scenes had names of their own kept the scene file's name in `name`.
  const v1::Scene& stored = found->second.scene;
  return {found->second.folder, stored.file().empty() ? stored.name() : stored.file(), stored.builtin()};
}

SceneForJob SceneStore::load(const std::string& id) {
  Located located;
  {
    std::lock_guard lock(mutex_);
    located = locate(id);
    const std::string hash = located.builtin ? cornell_hash_ : "sha256:" + id;
    if (std::shared_ptr<const RenderScene> scene = cached(id)) return {scene, hash, true};
  }
  RenderScene scene = load_render_scene((located.folder / located.file).string(), scene_options());
  scene.source = located.file;
  for (std::string& warning : scene.warnings) warning = without_folder(warning, located.folder);
  auto shared = std::make_shared<const RenderScene>(std::move(scene));
  std::lock_guard lock(mutex_);
  if (scenes_.contains(id)) remember(id, shared);
  return {shared, "sha256:" + id, false};
}

std::vector<AnimationSummary> SceneStore::animations(const std::string& id) {
  Located located;
  {
    std::lock_guard lock(mutex_);
    if (const auto found = animations_.find(id); found != animations_.end()) return found->second;
    if (!scenes_.contains(id)) return {};
    located = locate(id);
  }
  if (located.builtin) return {};
  std::vector<AnimationSummary> animations = list_animations((located.folder / located.file).string());
  std::lock_guard lock(mutex_);
  if (scenes_.contains(id)) animations_[id] = animations;
  return animations;
}

AnimatedSceneForJob SceneStore::animated(const std::string& id, size_t animation_index) {
  Located located;
  {
    std::lock_guard lock(mutex_);
    located = locate(id);
  }
  if (located.builtin) {
    throw ApiError(ErrorCode::invalid_argument, "frames: the built-in scene '" + id + "' has no animation", "frames");
  }
  return {std::make_unique<FramePoser>(located.folder / located.file, animation_index, scene_options(), located.file,
                                       located.folder),
          "sha256:" + id};
}

}  // namespace dacrt::server
