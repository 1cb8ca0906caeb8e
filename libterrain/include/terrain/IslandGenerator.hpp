#pragma once

#include <terrain/Heightfield.hpp>
#include <terrain/IslandDesc.hpp>

namespace terrain {

// A seedable procedural island (see IslandDesc). Deterministic for a given desc, independent of
// the thread count. Throws Error for an invalid desc or a size over the heightfield memory limit.
Heightfield generateIsland(const IslandDesc& desc = {});

} // namespace terrain
