#pragma once

// Preetham, Shirley and Smits, "A Practical Analytic Model for Daylight" (SIGGRAPH 1999): the
// clear sky's radiance in any direction from the sun's direction and the air's turbidity T.
// Luminance Y (kcd/m^2) and chromaticity x, y each follow Perez's five-parameter distribution,
// scaled to the zenith's value, whose fits in T and the sun's zenith angle are the paper's
// (its appendix A.2, and eq. (1) for the zenith luminance). The sky shader evaluates the same
// distribution with these numbers as uniforms (shaders/sky_preetham.frag); the CPU version is
// what the tests check.
#include <glm/vec3.hpp>

namespace terrain::detail {

struct PreethamSky {
    // Perez's A..E for (Y, x, y), one vec3 per letter.
    glm::vec3 a{}, b{}, c{}, d{}, e{};
    glm::vec3 zenith{};     // (Y, x, y) at the zenith; Y in kcd/m^2
    glm::vec3 toSun{};      // unit vector toward the sun, above the horizon (clamped there)
    float sunZenith = 0.0f; // the sun's zenith angle, radians (at most 89 degrees)

    // For a sun toward `toSun` (any length; a sun below 1 degree of elevation is held there,
    // where the model's fits end) and turbidity in [1.7, 10].
    static PreethamSky make(glm::vec3 toSun, float turbidity);

    // (Y, x, y) seen along unit `direction` (held at the horizon below it).
    glm::vec3 yxy(glm::vec3 direction) const;
    // What scales Perez's distribution to the zenith's value: zenith / perez(zenith direction),
    // one value per sky, so yxy(v) = zenithScale() * perez(v).
    glm::vec3 zenithScale() const;
    // Linear sRGB (Rec. 709 primaries), white-balanced (kSkyWhiteBalance), seen along
    // `direction`, in kcd/m^2.
    glm::vec3 linearRgb(glm::vec3 direction) const;
};

// The model's chromaticities put white at equal energy (x = y = 1/3), which sRGB's D65 white
// shows pink: each channel scaled so that white is (1, 1, 1) again (luminance unchanged), which
// leaves the horizon the grey-blue it looks rather than rose.
inline constexpr glm::vec3 kSkyWhiteBalance{1.0f / 1.2048f, 1.0f / 0.9484f, 1.0f / 0.9087f};

// CIE (Y, x, y) to linear sRGB.
glm::vec3 yxyToLinearRgb(glm::vec3 yxy);

// The fraction of sunlight that crosses the air toward the sun at `sunZenith` radians, per
// linear sRGB channel: Rayleigh and aerosol (Angstrom, its beta from the turbidity) optical
// depths at 680, 550 and 440 nm times the Kasten-Young relative air mass. Reddens and dims the
// sun as it sets.
glm::vec3 sunTransmittance(float sunZenith, float turbidity);

// The sky's light on a surface facing straight up, and on one facing straight down (the light the
// ground throws back up), per linear sRGB channel as a fraction of the sun's illuminance on a
// surface square to it. The sky's part is Preetham's radiance integrated over the hemisphere
// against the cosine (kcd/m^2 times steradians: klx); the sun's is the extraterrestrial 128 klx
// times sunTransmittance's luminance. The ground reflects `groundAlbedo` of the sun and sky on it.
struct SkyIrradiance {
    glm::vec3 fromAbove{0.0f};
    glm::vec3 fromBelow{0.0f};
};
SkyIrradiance skyIrradiance(const PreethamSky& sky, float turbidity, float groundAlbedo);

} // namespace terrain::detail
