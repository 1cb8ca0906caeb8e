#pragma once

#include <terrain/HeightTileCache.hpp>
#include <terrain/Heightfield.hpp>

namespace terrain::detail {

// A streamed field's coarse copy: the finest of its `residentLevels` coarsest levels (resident in
// `cache`), resampled bilinearly onto a grid of about as many points over the field's exact
// extent and world frame. What stands in for the whole field where one is needed at once (LOD
// boxes, fitting a scene, water depth, camera collision, shadow fitting).
Heightfield coarseHeightfield(const HeightTileCache& cache, int residentLevels);

} // namespace terrain::detail
