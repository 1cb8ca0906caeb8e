#pragma once

// A program class's variants by their fixed bools (gl::FixedBool), each compiled the first time
// a draw asks for it and kept for the renderer's lifetime. A handful exist per renderer: the
// features of a scene rarely change, and the passes of a frame differ in one or two (the
// reflection draws without shadows).

#include "gl/GlFunctions.hpp"
#include "gl/Program.hpp"

#include <memory>
#include <utility>
#include <vector>

namespace terrain::detail {

template <class P>
class ProgramVariants {
public:
    // The variant compiled with `fixed`; the one with nothing fixed when the current context has
    // variants off (GlContext::setShaderVariants). P's constructor takes the fixed bools.
    const P& get(std::vector<gl::FixedBool> fixed) {
        if (gl::detail::t_current != nullptr && !gl::detail::t_current->shaderVariants) {
            fixed.clear();
        }
        for (const auto& [key, program] : m_variants) {
            if (key == fixed) {
                return *program;
            }
        }
        auto program = std::make_unique<P>(fixed);
        const P& made = *program;
        m_variants.emplace_back(std::move(fixed), std::move(program));
        return made;
    }
    std::size_t size() const { return m_variants.size(); }

private:
    std::vector<std::pair<std::vector<gl::FixedBool>, std::unique_ptr<P>>> m_variants;
};

} // namespace terrain::detail
