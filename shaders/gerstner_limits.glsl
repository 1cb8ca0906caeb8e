// The one definition of the Gerstner wave limit, read by both languages: shaders include it
// through the shader preprocessor, libterrain/src/core/GerstnerWaves.cpp includes it as C++ and
// static_asserts that it equals terrain::kMaxGerstnerWaves. Keep it a bare #define.
#define GERSTNER_MAX_WAVES 16
