#pragma once
// Render scenes that need no file: the built-in Cornell-box room (the renderer's default scene), geometry-only
// scenes dressed with a default material, and the one entry point that turns a user's scene string into a
// RenderScene.

#include <string>

#include "scene/loaded_scene.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"

namespace dacrt {

/// A room after the Cornell box (Goral et al. 1984; the measured data set of the Cornell Program of Computer
/// Graphics): x in [-1, 1], y in [0, 2], z in [-1, 1], open at z = +1, white floor, ceiling and back wall, a red
/// wall at x = -1 and a green one at x = +1, a short and a tall white box turned towards each other, and a
/// quad area light just below the ceiling emitting (17, 12, 4) (emissive (1, 12/17, 4/17) with
/// KHR_materials_emissive_strength 17). Diffuse materials: metallic 0, roughness 1. One camera at z = 3.9
/// looking into the open side. Every face has its own four vertices (flat normals, uvs 0..1 across the face).
/// Built in code, the same bits on every call.
RenderScene make_cornell_box();

/// `scene` (meant for the procedural scenes) as a RenderScene: one default grey material (default_material.h),
/// area-weighted vertex normals, uvs 0, its camera as the only camera, source "builtin:<name>".
RenderScene render_scene_from_geometry(LoadedScene scene);

/// "cornell" or "" -> make_cornell_box(); a procedural scene name (procedural_scene_names()) ->
/// render_scene_from_geometry(make_procedural_scene(name)); a path ending in .gltf or .glb (any case) ->
/// load_render_scene(path). Throws std::invalid_argument naming the valid choices for anything else, and
/// whatever the chosen loader throws.
RenderScene load_render_scene_any(const std::string& name_or_path);
/// The same with the glTF loader's options; a built-in scene given an animation time is refused (built-in
/// scenes do not move).
RenderScene load_render_scene_any(const std::string& name_or_path, const RenderSceneOptions& options);

}  // namespace dacrt
