#pragma once

#include <terrain/Image.hpp>

#include <cstdint>

namespace terrain::detail {

// An 8- or 16-bit image of 3 or 4 channels as RGBA8, for maps whose four channels each mean
// something (splat weights, layer maps): 16-bit values are rounded to 8 bits, and an RGB image
// gets `alpha` in its fourth channel (where GL would read 1 for a missing one). The caller
// checks the channel count first, naming its key.
Image rgba8(Image image, std::uint8_t alpha);

} // namespace terrain::detail
