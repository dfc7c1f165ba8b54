#pragma once
// A glTF 2.0 file as everything the renderer needs (render_scene.h): the same world-space triangles as
// load_gltf_geometry, plus shading normals, TEXCOORD_n, COLOR_0, materials with their decoded textures, punctual lights
// and perspective cameras.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "scene/render_scene.h"

namespace dacrt {

/// How much memory a file's textures may take once decoded (each pixel is 4 floats, 16 bytes, per copy), so
/// that a service can load files it did not write. Both are checked against the size an image declares in its
/// header, before it is decoded; a texture over either is a warning and is ignored (its slots use the factor).
struct TextureLimits {
  int64_t max_pixels = kMaxImagePixels;  ///< one texture's width * height
  uint64_t max_total_bytes = std::numeric_limits<uint64_t>::max();  ///< all decoded textures of the file together
};

/// Loads `path` (.gltf with external or data-URI buffers and images, or .glb), using the scene and node
/// transforms as load_gltf_geometry does; its triangles are the same, in the same order.
///
/// - normals: the file's NORMAL through the inverse transpose of the node matrix, normalised; where a value
///   is zero or not finite, the area-weighted normal of the world-space triangles (with a warning). A primitive
///   without NORMAL is flat-shaded, as glTF 2.0 §3.7.2.1 requires: its vertices' normals are zero, which
///   the renderer reads as "use the face normal" (options.smooth_missing_normals: area-weighted instead).
///   Primitives with different materials or attributes never share vertices.
/// - uvs: TEXCOORD_0 (float or normalized 8/16-bit), 0 where absent; extra_uvs: TEXCOORD_1.. up to the highest
///   set any primitive has. colors: COLOR_0 as RGBA (1 where a primitive lacks it), empty when none has it.
/// - texture slots carry their texCoord set, their glTF sampler (wrap modes, filters) and KHR_texture_transform;
///   KHR_materials_unlit sets Material::unlit; cull_back_faces is set (glTF's winding is a contract).
/// - materials: the file's, in file order, then a default grey one (default_material.h) when some primitive
///   has no material; triangle_material per triangle.
/// - textures: decoded by OpenImageIO from bufferViews, data URIs or files beside the glTF; base colour and
///   emissive ones converted from sRGB to linear (a separate copy when an image also serves as data).
/// - lights: KHR_lights_punctual nodes in node order; cameras: perspective camera nodes in node order.
/// - warnings: everything repaired or ignored. A missing or undecodable texture is one of them (the slot is
///   -1, so the factor applies), and so is one over the TextureLimits, as are out-of-range factors (clamped)
///   and unsupported extensions.
///
/// Throws SceneError with load_gltf_geometry's messages for a bad file, and for an out-of-range material or
/// light index, attribute counts that differ from POSITION's, or a camera or light node whose transform gives
/// no usable pose.
struct RenderSceneOptions {
  /// Shade primitives without NORMAL with area-weighted vertex normals instead of the specification's flat ones
  /// (what some exporters' users expect from older renderers).
  bool smooth_missing_normals = false;
  /// The defaults are dacrt-render's (any image the readers take, no total budget).
  TextureLimits textures;
  /// Pose the nodes as animation `animation` (an index or a name; empty: the first) has them at this time in
  /// seconds (held before its first keyframe and after its last). Unset: the nodes' static transforms. Node
  /// translation, rotation and scale channels move meshes, cameras and lights; skins and morph weights deform
  /// meshes. (For many frames of one file, AnimatedGltfScene reads it once.)
  std::optional<double> animation_time;
  std::string animation;
};

RenderScene load_render_scene(const std::string& path, const RenderSceneOptions& options = {});

/// A file's animations: name and the times of its first and last keyframe (seconds), in file order, read and
/// checked as load_render_scene would (SceneError for a malformed one).
struct AnimationSummary {
  std::string name;
  double start = 0, end = 0;
};
std::vector<AnimationSummary> list_animations(const std::string& path);

/// How messages and the EXRs' dacrt/animation name an animation: its index, then its name if it has one
/// ("0 'Walk'", or "1").
std::string animation_label(size_t index, const std::string& name);

/// The last frame that still lies within an animation ending at `end` seconds, at `fps` frames per second
/// (frame n at n / fps; a hair of tolerance for n / fps landing just past a keyframe time written in decimal).
int last_frame_within(double end, double fps);

/// The index of the animation `name_or_index` names (a decimal index or a name; empty: 0). Throws SceneError
/// listing the file's animations when none matches.
size_t choose_animation(const std::vector<AnimationSummary>& animations, const std::string& name_or_index,
                        const std::string& path);

}  // namespace dacrt
