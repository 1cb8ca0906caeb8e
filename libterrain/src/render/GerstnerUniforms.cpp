#include "render/GerstnerUniforms.hpp"

#include <array>

namespace terrain {

void setGerstnerUniforms(const gl::Program& program, const GerstnerWaves& waves, double time) {
    waves.validate(); // the arrays below hold kMaxGerstnerWaves; never upload past them
    std::array<float, 2 * kMaxGerstnerWaves> direction{};
    std::array<float, kMaxGerstnerWaves> waveNumber{};
    std::array<float, kMaxGerstnerWaves> amplitude{};
    std::array<float, kMaxGerstnerWaves> steepness{};
    std::array<float, kMaxGerstnerWaves> phase{};
    const auto count = static_cast<GLsizei>(waves.waves.size());
    for (GLsizei i = 0; i < count; ++i) {
        const GerstnerWave& wave = waves.waves[std::size_t(i)];
        direction[2 * std::size_t(i)] = wave.direction.x;
        direction[2 * std::size_t(i) + 1] = wave.direction.y;
        waveNumber[std::size_t(i)] = wave.waveNumber();
        amplitude[std::size_t(i)] = wave.amplitude;
        steepness[std::size_t(i)] = wave.steepness;
        phase[std::size_t(i)] = wave.phaseAt(time);
    }
    program.use();
    glUniform1i(program.location("uGerstnerCount"), count);
    if (count == 0) {
        return;
    }
    // The location of an array's first element addresses the whole array with a count.
    glUniform2fv(program.location("uGerstnerDirection"), count, direction.data());
    glUniform1fv(program.location("uGerstnerWaveNumber"), count, waveNumber.data());
    glUniform1fv(program.location("uGerstnerAmplitude"), count, amplitude.data());
    glUniform1fv(program.location("uGerstnerSteepness"), count, steepness.data());
    glUniform1fv(program.location("uGerstnerPhase"), count, phase.data());
}

} // namespace terrain
