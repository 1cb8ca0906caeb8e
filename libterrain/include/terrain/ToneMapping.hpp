#pragma once

namespace terrain {

// How the HDR frame's linear colour becomes displayable colour (PostDesc::toneMapping).
enum class ToneMapping {
    // Clamped at 1: what an LDR renderer shows (the reference's look).
    None,
    // The ACES filmic curve in Narkowicz's fit ("ACES Filmic Tone Mapping Curve", 2015):
    // highlights roll off instead of clipping, shadows keep a little contrast.
    Aces,
};

} // namespace terrain
