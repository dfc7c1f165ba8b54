#pragma once
// render() with the effect analysis replaced by a given set of stages: what the tests use to show that a
// stage the analysis turned on is genuinely needed (switching it off changes the image).

#include "render/effects.h"
#include "render/renderer.h"

namespace dacrt {

/// As render(), but builds exactly the stages of `effects` (statistics.effects reports effects.decisions).
RenderResult render_with_effects(const RenderScene& scene, const RenderSettings& settings, const EffectSet& effects,
                                 const ProgressCallback& progress = {});

}  // namespace dacrt
