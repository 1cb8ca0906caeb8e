#pragma once

#include <functional>

namespace terrain {

// World height of the ground (terrain surface) at world (x, z). Used by the camera to stay above
// the terrain and by the weather to let particles die on it. An empty function means "no ground".
// It is called from per-frame updates, so it must not throw; return a very low value (e.g.
// -infinity) where there is no terrain.
using GroundHeightQuery = std::function<float(float x, float z)>;

} // namespace terrain
