#pragma once

#include <cstdint>

namespace terrain {

// Number of GL objects (buffers, vertex arrays, textures, framebuffers, renderbuffers, programs,
// shaders, queries) that libterrain created and has not yet deleted, over all contexts. Resource
// tests use it to prove that destroying a Scene or a context frees everything it made.
std::int64_t liveGlObjectCount();

} // namespace terrain
