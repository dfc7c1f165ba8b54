#pragma once
// The scenes of the service: the built-in Cornell box plus uploads stored content-addressed under
// <data>/scenes/<id>/ (the uploaded files and scene.json, the v1::Scene record), and an LRU cache of loaded
// RenderScenes so that jobs on the same scene do not load it again.
//
// An upload (its files in the sub-folders they were sent with; an archive unpacked, scene_archive.h) is staged
// in <data>/uploads/<random>/, checked (scene_upload_check.h), loaded, hashed, and only then
// renamed into scenes/ in one step, so scenes/ never holds half an upload; uploads/ is emptied at start.
// Thread safety: every member may be called from any thread; loading happens outside the lock.

#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"
#include "server/core/backend.h"
#include "server/core/frame_poser.h"
#include "server/core/service_config.h"

namespace dacrt::server {

/// A scene ready to render, and what identifies it in an EXR's dacrt/sceneHash.
struct SceneForJob {
  std::shared_ptr<const RenderScene> scene;  ///< source: the uploaded file's name (or "builtin:cornell")
  std::string hash;                          ///< "sha256:" + 64 hex digits, as dacrt-render writes it
  bool from_cache = false;                   ///< false: it was loaded from disk for this call
};

/// A frame job's scene: posed per frame, and its dacrt/sceneHash.
struct AnimatedSceneForJob {
  std::unique_ptr<FramePoser> poser;
  std::string hash;
};

class SceneStore {
 public:
  /// Reads every stored scene record and builds the built-in scene. Throws ApiError(internal) for folders it
  /// cannot read.
  SceneStore(std::filesystem::path scenes_folder, std::filesystem::path uploads_folder, int cache_capacity,
             ServiceLimits limits);

  /// Backend::upload_scene.
  UploadResult upload(std::vector<UploadedFile> files, const std::string& name);
  std::optional<v1::Scene> find(const std::string& id) const;
  v1::Scene get(const std::string& id) const;  ///< ApiError(not_found)
  std::vector<v1::Scene> list() const;         ///< built-in first, then uploads by time
  size_t count() const;                        ///< built-in included
  /// Removes an uploaded scene and its files. ApiError(not_found); ApiError(conflict) for a built-in scene. Whether
  /// jobs still need it is the caller's question.
  void remove(const std::string& id);
  /// The scene for a job, from the cache or loaded from its files. ApiError(not_found) when it no longer exists;
  /// the loader's exceptions when its files became unreadable.
  SceneForJob load(const std::string& id);
  /// The animations of a scene's file (list_animations), for a frame job's checks: none for the built-in scene
  /// and for a scene that does not exist (the caller refuses that). Read once per scene, then remembered (a
  /// stored scene never changes). SceneError when its file became unreadable.
  std::vector<AnimationSummary> animations(const std::string& id);
  /// The scene of a frame job, read once for the whole sequence and posed per frame at animation
  /// `animation_index`. ApiError(not_found) when it no longer exists; ApiError(invalid_argument) for the
  /// built-in scene (it does not move); the loader's exceptions otherwise.
  AnimatedSceneForJob animated(const std::string& id, size_t animation_index);

 private:
  struct Stored {
    v1::Scene scene;
    std::filesystem::path folder;  ///< empty for built-in scenes
  };
  /// Where a stored scene's file is (under mutex_): its folder, and the file's path inside the upload.
  struct Located {
    std::filesystem::path folder;
    std::string file;
    bool builtin = false;
  };
  Located locate(const std::string& id) const;  // ApiError(not_found); with mutex_ held

  void read_stored_scenes();
  TextureLimits texture_limits() const;
  /// How uploaded scenes are loaded: this server's texture limits, static transforms.
  RenderSceneOptions scene_options() const;
  std::shared_ptr<const RenderScene> cached(const std::string& id);  // with mutex_ held
  void remember(const std::string& id, std::shared_ptr<const RenderScene> scene);  // with mutex_ held

  std::filesystem::path scenes_folder_;
  std::filesystem::path uploads_folder_;
  size_t cache_capacity_;
  ServiceLimits limits_;

  mutable std::mutex mutex_;
  std::map<std::string, Stored> scenes_;
  std::shared_ptr<const RenderScene> cornell_;
  std::string cornell_hash_;
  std::list<std::pair<std::string, std::shared_ptr<const RenderScene>>> cache_;  ///< most recently used first
  std::map<std::string, std::vector<AnimationSummary>> animations_;  ///< by scene id, once read
};

}  // namespace dacrt::server
