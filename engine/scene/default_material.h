#pragma once
// The material of surfaces that name none: a glTF primitive without "material", or a geometry-only scene.

#include "scene/render_scene.h"

namespace dacrt {

/// Diffuse mid grey: base colour 0.8, metallic 0, roughness 1. Not the glTF specification's default material
/// (white and fully metallic, which renders as a rough mirror), because a renderer's fallback should show the
/// shape under its lights, as viewers and DCC tools do.
inline Material default_material() {
  Material m;
  m.name = "default";
  m.base_color[0] = m.base_color[1] = m.base_color[2] = 0.8f;
  m.metallic = 0.f;
  m.roughness = 1.f;
  return m;
}

}  // namespace dacrt
