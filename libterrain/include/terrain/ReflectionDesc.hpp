#pragma once

namespace terrain {

// The planar reflection's own render target.
struct ReflectionDesc {
    bool enabled = true;
    // Target size as a fraction of the window (default half), used when width/height are 0.
    float resolutionScale = 0.5f;
    // Fixed target size in pixels; 0 means "resolutionScale times the window".
    int width = 0;
    int height = 0;
    // Height above the water plane kept by the clip plane, world units: a small positive value
    // hides the seam where terrain meets the water (default 0.02).
    float clipOffset = 0.02f;
    // Store the reflection in linear RGBA16F, so reflected highlights keep their brightness in an
    // HDR frame; false: sRGB8 (the reference look), where they clip at white.
    bool hdr = true;

    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
