#include <terrain/GerstnerWave.hpp>

#include <terrain/Error.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace terrain {
namespace {

// A direction further than this from unit length is an error rather than being normalised
// silently: the horizontal displacement Q A D would otherwise scale with it.
constexpr float kDirectionTolerance = 1e-3f;

[[noreturn]] void fail(std::string_view name, std::string_view field, float value,
                       std::string_view rule) {
    std::ostringstream message;
    message << name << "." << field << " = " << value << ": " << rule;
    throw Error(ErrorCode::InvalidValue, message.str());
}

} // namespace

float GerstnerWave::waveNumber() const {
    return 2.0f * std::numbers::pi_v<float> / wavelength;
}

float GerstnerWave::omega() const {
    return deepWater ? std::sqrt(kGravity * waveNumber()) : angularFrequency;
}

float GerstnerWave::phaseSpeed() const {
    return omega() / waveNumber();
}

float GerstnerWave::phaseAt(double time) const {
    const double unreduced = double(phase) - double(omega()) * time;
    return float(std::remainder(unreduced, 2.0 * std::numbers::pi));
}

void GerstnerWave::validate(std::string_view name) const {
    const float length = std::sqrt(direction.x * direction.x + direction.y * direction.y);
    if (!std::isfinite(direction.x) || !std::isfinite(direction.y)) {
        throw Error(ErrorCode::InvalidValue,
                    std::string(name) + ".direction is not finite: give a unit vector (x, z)");
    }
    if (length == 0.0f) {
        throw Error(
            ErrorCode::InvalidValue,
            std::string(name) +
                ".direction is zero: give the unit direction of travel (x, z), e.g. (1, 0)");
    }
    if (std::abs(length - 1.0f) > kDirectionTolerance) {
        fail(name, "direction length", length, "must be 1 (normalise the direction)");
    }
    if (!std::isfinite(wavelength) || wavelength <= 0.0f) {
        fail(name, "wavelength", wavelength, "must be > 0 world units (k = 2 pi / wavelength)");
    }
    if (!std::isfinite(amplitude) || amplitude < 0.0f) {
        fail(name, "amplitude", amplitude, "must be >= 0 world units");
    }
    if (!std::isfinite(steepness) || steepness < 0.0f || steepness > 1.0f) {
        fail(name, "steepness", steepness, "must be in [0, 1] (1 = trochoid, 0 = sine wave)");
    }
    if (!deepWater && (!std::isfinite(angularFrequency) || angularFrequency < 0.0f)) {
        fail(name, "angularFrequency", angularFrequency,
             "must be >= 0 rad/s (the direction gives the travel)");
    }
    if (!std::isfinite(phase)) {
        fail(name, "phase", phase, "must be finite radians");
    }
}

} // namespace terrain
