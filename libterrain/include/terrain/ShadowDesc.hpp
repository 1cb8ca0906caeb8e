#pragma once

namespace terrain {

// The sun's shadow map of the terrain.
struct ShadowDesc {
    bool enabled = true;
    int resolution = 2048; // shadow map edge, texels (the reference used 4096)
    float bias =
        0.0015f; // constant depth bias, in depth-map units (0..1 over the light's depth range)
    float slopeBias = 0.003f; // extra bias times tan(angle between normal and light)
    // PCF kernel radius in texels: (2r + 1)^2 taps. Every tap is hardware-filtered (a 2x2 PCF),
    // so 0, the default, is already PCF: soft edges at one tap per fragment (cheap on llvmpipe,
    // where 3 x 3 taps cost about a third of a frame).
    int pcfRadius = 0;
    // Shadow strength on diffuse light (1 = the reference: no diffuse in shadow).
    float strength = 1.0f;

    // Throws Error naming the field when a value is out of range.
    void validate() const;
};

} // namespace terrain
