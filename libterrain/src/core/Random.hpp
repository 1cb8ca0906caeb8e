#pragma once

#include <cstdint>

namespace terrain::detail {

// SplitMix64 finaliser: a cheap bijective 64-bit mix. Used to turn (seed, particle, generation)
// keys into independent generator states, so a particle's random draws depend only on its key and
// not on the order in which particles happen to be processed.
constexpr std::uint64_t mix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// A generator state for one key under one seed.
constexpr std::uint64_t keyedSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0) {
    return mix64(mix64(mix64(seed) ^ a) ^ b);
}

// PCG32 (XSH-RR, 64-bit state, 32-bit output; O'Neill 2014). Small, fast, statistically sound
// and fully specified, so a seed gives the same sequence on every platform, unlike std::
// distributions whose output is implementation-defined.
class Pcg32 {
public:
    explicit constexpr Pcg32(std::uint64_t seed, std::uint64_t stream = 0)
        : m_inc((stream << 1u) | 1u) {
        next();
        m_state += seed;
        next();
    }

    // Next 32 uniformly distributed bits.
    constexpr std::uint32_t next() {
        const std::uint64_t old = m_state;
        m_state = old * 6364136223846793005ull + m_inc;
        const auto xorShifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorShifted >> rot) | (xorShifted << ((32u - rot) & 31u));
    }

    // Uniform float in [0, 1): the top 24 bits, so every value is exactly representable.
    constexpr float uniform() { return static_cast<float>(next() >> 8u) * 0x1.0p-24f; }

    // Uniform float in [lo, hi).
    constexpr float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

private:
    std::uint64_t m_state = 0;
    std::uint64_t m_inc;
};

} // namespace terrain::detail
