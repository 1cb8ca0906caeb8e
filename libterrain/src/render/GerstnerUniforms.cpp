#include "render/GerstnerUniforms.hpp"

#include <array>

namespace terrain {

GerstnerUniforms::GerstnerUniforms(const gl::Program& program)
    : m_count(program.uniform<int>("uGerstnerCount"))
    , m_direction(program.uniformArray<glm::vec2>("uGerstnerDirection", kMaxGerstnerWaves))
    , m_waveNumber(program.uniformArray<float>("uGerstnerWaveNumber", kMaxGerstnerWaves))
    , m_amplitude(program.uniformArray<float>("uGerstnerAmplitude", kMaxGerstnerWaves))
    , m_steepness(program.uniformArray<float>("uGerstnerSteepness", kMaxGerstnerWaves))
    , m_phase(program.uniformArray<float>("uGerstnerPhase", kMaxGerstnerWaves)) {}

void GerstnerUniforms::set(const GerstnerWaves& waves, double time) const {
    waves.validate(); // the arrays below hold kMaxGerstnerWaves; never upload past them
    std::array<glm::vec2, kMaxGerstnerWaves> direction{};
    std::array<float, kMaxGerstnerWaves> waveNumber{};
    std::array<float, kMaxGerstnerWaves> amplitude{};
    std::array<float, kMaxGerstnerWaves> steepness{};
    std::array<float, kMaxGerstnerWaves> phase{};
    const std::size_t count = waves.waves.size();
    for (std::size_t i = 0; i < count; ++i) {
        const GerstnerWave& wave = waves.waves[i];
        direction[i] = wave.direction;
        waveNumber[i] = wave.waveNumber();
        amplitude[i] = wave.amplitude;
        steepness[i] = wave.steepness;
        phase[i] = wave.phaseAt(time);
    }
    m_count.set(int(count));
    if (count == 0) {
        return;
    }
    m_direction.set(std::span(direction).first(count));
    m_waveNumber.set(std::span(waveNumber).first(count));
    m_amplitude.set(std::span(amplitude).first(count));
    m_steepness.set(std::span(steepness).first(count));
    m_phase.set(std::span(phase).first(count));
}

} // namespace terrain
