#pragma once

#include <terrain/ToneMapping.hpp>

namespace terrain {

// How a Scene's frame reaches the output: shaded in linear HDR, exposed, tone mapped, encoded
// as sRGB and anti-aliased. With hdr off the passes draw straight into the (sRGB) output, as
// the reference did, and the other keys here have no effect.
struct PostDesc {
    bool hdr = true;       // shade into an RGBA16F target, then tone map it into the output
    float exposure = 1.0f; // multiplies the linear colour before tone mapping (> 0)
    ToneMapping toneMapping = ToneMapping::Aces;
    bool fxaa = true; // FXAA on the tone-mapped frame (Lottes 2009, the "console" variant)

    // Throws Error naming the field ("post.exposure") when a value is out of range.
    void validate() const;
};

} // namespace terrain
