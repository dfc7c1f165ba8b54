#pragma once
// Internal to engine/scene: one builder per procedural scene (hall_scene.cpp, atrium_scene.cpp,
// terrain_scene.cpp). make_procedural_scene() dispatches to them and validates the result.

#include "scene/loaded_scene.h"

namespace dacrt::procedural {

LoadedScene make_hall();
LoadedScene make_atrium();
LoadedScene make_terrain();

}  // namespace dacrt::procedural
