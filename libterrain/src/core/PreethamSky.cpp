#include "core/PreethamSky.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace terrain::detail {
namespace {

constexpr float kMaxSunZenith = 89.0f * glm::pi<float>() / 180.0f;
constexpr float kHorizonCos = 0.01f; // directions at or below the horizon are seen at this cos

// Perez et al.'s distribution: the relative radiance at zenith angle theta (given as its cos)
// and angle gamma from the sun.
glm::vec3 perez(const PreethamSky& s, float cosTheta, float gamma) {
    const float cosGamma = std::cos(gamma);
    const glm::vec3 one(1.0f);
    const float invCos = 1.0f / std::max(cosTheta, kHorizonCos);
    return (one + s.a * glm::exp(s.b * invCos)) *
           (one + s.c * glm::exp(s.d * gamma) + s.e * (cosGamma * cosGamma));
}

// The paper's zenith chromaticity fit: T^2, T and 1 rows times (theta^3, theta^2, theta, 1).
float zenithChromaticity(const float m[3][4], float t, float theta) {
    const float th[4] = {theta * theta * theta, theta * theta, theta, 1.0f};
    float rows[3] = {0.0f, 0.0f, 0.0f};
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 4; ++k) {
            rows[r] += m[r][k] * th[k];
        }
    }
    return t * t * rows[0] + t * rows[1] + rows[2];
}

} // namespace

PreethamSky PreethamSky::make(glm::vec3 toSun, float t) {
    PreethamSky s;
    const float length = glm::length(toSun);
    glm::vec3 sun = length > 0.0f ? toSun / length : glm::vec3(0.0f, 1.0f, 0.0f);
    float zenithAngle = std::acos(std::clamp(sun.y, -1.0f, 1.0f));
    if (zenithAngle > kMaxSunZenith) {
        zenithAngle = kMaxSunZenith;
        const float horizontal = std::hypot(sun.x, sun.z);
        const float h = std::sin(kMaxSunZenith);
        sun = horizontal > 0.0f ? glm::vec3(sun.x / horizontal * h, std::cos(kMaxSunZenith),
                                            sun.z / horizontal * h)
                                : glm::vec3(h, std::cos(kMaxSunZenith), 0.0f);
    }
    s.toSun = sun;
    s.sunZenith = zenithAngle;
    // Appendix A.2: the distribution coefficients, linear in T, for Y, x and y.
    s.a = {0.1787f * t - 1.4630f, -0.0193f * t - 0.2592f, -0.0167f * t - 0.2608f};
    s.b = {-0.3554f * t + 0.4275f, -0.0665f * t + 0.0008f, -0.0950f * t + 0.0092f};
    s.c = {-0.0227f * t + 5.3251f, -0.0004f * t + 0.2125f, -0.0079f * t + 0.2102f};
    s.d = {0.1206f * t - 2.5771f, -0.0641f * t - 0.8989f, -0.0441f * t - 1.6537f};
    s.e = {-0.0670f * t + 0.3703f, -0.0033f * t + 0.0452f, -0.0109f * t + 0.0529f};
    const float chi = (4.0f / 9.0f - t / 120.0f) * (glm::pi<float>() - 2.0f * zenithAngle);
    const float luminance = (4.0453f * t - 4.9710f) * std::tan(chi) - 0.2155f * t + 2.4192f;
    static constexpr float kX[3][4] = {{0.00166f, -0.00375f, 0.00209f, 0.0f},
                                       {-0.02903f, 0.06377f, -0.03202f, 0.00394f},
                                       {0.11693f, -0.21196f, 0.06052f, 0.25886f}};
    static constexpr float kY[3][4] = {{0.00275f, -0.00610f, 0.00317f, 0.0f},
                                       {-0.04214f, 0.08970f, -0.04153f, 0.00516f},
                                       {0.15346f, -0.26756f, 0.06670f, 0.26688f}};
    s.zenith = {luminance, zenithChromaticity(kX, t, zenithAngle),
                zenithChromaticity(kY, t, zenithAngle)};
    return s;
}

glm::vec3 PreethamSky::yxy(glm::vec3 direction) const {
    const glm::vec3 v = glm::normalize(direction);
    const float gamma = std::acos(std::clamp(glm::dot(v, toSun), -1.0f, 1.0f));
    return zenithScale() * perez(*this, v.y, gamma);
}

glm::vec3 PreethamSky::zenithScale() const {
    return zenith / perez(*this, 1.0f, sunZenith);
}

glm::vec3 PreethamSky::linearRgb(glm::vec3 direction) const {
    return yxyToLinearRgb(yxy(direction)) * kSkyWhiteBalance;
}

glm::vec3 yxyToLinearRgb(glm::vec3 c) {
    const float y = std::max(c.z, 1e-4f);
    const float bigX = c.y / y * c.x;
    const float bigZ = (1.0f - c.y - c.z) / y * c.x;
    return {3.2406f * bigX - 1.5372f * c.x - 0.4986f * bigZ,
            -0.9689f * bigX + 1.8758f * c.x + 0.0415f * bigZ,
            0.0557f * bigX - 0.2040f * c.x + 1.0570f * bigZ};
}

glm::vec3 sunTransmittance(float sunZenith, float turbidity) {
    const float degrees = std::min(sunZenith, kMaxSunZenith) * 180.0f / glm::pi<float>();
    // Kasten and Young (1989), with the zenith angle in degrees.
    const float airMass = 1.0f / (std::cos(std::min(sunZenith, kMaxSunZenith)) +
                                  0.50572f * std::pow(96.07995f - degrees, -1.6364f));
    // Rayleigh optical depth of the whole atmosphere at 680, 550, 440 nm; aerosols by
    // Angstrom's law tau = beta * lambda^-1.3 (lambda in micrometres), beta growing with T as
    // Preetham's appendix has it.
    const glm::vec3 rayleigh(0.036f, 0.097f, 0.236f);
    const float beta = 0.04608f * turbidity - 0.04586f;
    const glm::vec3 aerosol =
        beta * glm::vec3(std::pow(0.68f, -1.3f), std::pow(0.55f, -1.3f), std::pow(0.44f, -1.3f));
    return glm::exp(-airMass * (rayleigh + aerosol));
}

SkyIrradiance skyIrradiance(const PreethamSky& sky, float turbidity, float groundAlbedo) {
    // Midpoint rule over the upper hemisphere: 16 zenith by 32 azimuth cells, within 1% of a
    // 256 x 512 integration for every sun the model covers.
    constexpr int kZenith = 16;
    constexpr int kAzimuth = 32;
    const float dTheta = 0.5f * glm::pi<float>() / float(kZenith);
    const float dPhi = 2.0f * glm::pi<float>() / float(kAzimuth);
    glm::vec3 sum(0.0f);
    for (int i = 0; i < kZenith; ++i) {
        const float theta = (float(i) + 0.5f) * dTheta;
        const float weight = std::cos(theta) * std::sin(theta) * dTheta * dPhi;
        for (int j = 0; j < kAzimuth; ++j) {
            const float phi = (float(j) + 0.5f) * dPhi;
            const glm::vec3 direction(std::sin(theta) * std::cos(phi), std::cos(theta),
                                      std::sin(theta) * std::sin(phi));
            sum += glm::max(sky.linearRgb(direction), glm::vec3(0.0f)) * weight;
        }
    }
    constexpr float kExtraterrestrialKlx = 128.0f;
    const glm::vec3 transmittance = sunTransmittance(sky.sunZenith, turbidity);
    const float sunLuminance = glm::dot(transmittance, glm::vec3(0.2126f, 0.7152f, 0.0722f));
    const float sunKlx = kExtraterrestrialKlx * std::max(sunLuminance, 1e-4f);
    SkyIrradiance result;
    result.fromAbove = sum / sunKlx;
    const glm::vec3 sunTint = transmittance / std::max(sunLuminance, 1e-4f);
    result.fromBelow = groundAlbedo * (sunTint * std::cos(sky.sunZenith) + result.fromAbove);
    return result;
}

} // namespace terrain::detail
