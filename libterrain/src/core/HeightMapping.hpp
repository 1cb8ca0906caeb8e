#pragma once

#include <terrain/HeightfieldDesc.hpp>
#include <terrain/PixelType.hpp>

#include <glm/vec2.hpp>

#include <string_view>

namespace terrain {
struct HeightfieldSourceInfo;
}

namespace terrain::detail {

// How raw samples become world heights: (raw * scale + offset) * exaggeration. Heightfield and
// the height tile sources share it, so a tile holds exactly the heights the field would.
struct HeightMapping {
    float scale = 1.0f;
    float offset = 0.0f;
    float exaggeration = 1.0f;
    float operator()(float raw) const { return (raw * scale + offset) * exaggeration; }
};

// The mapping `desc` gives a source of `type` whose valid raw samples span rawMin..rawMax (the
// range matters for desc.normalize, and for the check): throws Error naming the source `name`
// when it would map them beyond the float range.
HeightMapping resolveHeightMapping(const HeightfieldDesc& desc, PixelType type, float rawMin,
                                   float rawMax, std::string_view name);

// Spacing and origin of the world frame (see Heightfield.hpp): a georeferenced source's from its
// metres, centred on its extent; a plain image's from horizontalScale, sample (0, 0) at the
// origin. Throws Error when horizontalScale is set for a georeferenced source.
void heightfieldPlacement(const HeightfieldSourceInfo& info, const HeightfieldDesc& desc,
                          glm::vec2& spacing, glm::vec2& origin);

} // namespace terrain::detail
