#pragma once

#include <terrain/FrameInputs.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/WaterDesc.hpp>

#include <memory>

namespace terrain {

// The water surface. Waves are evaluated in the vertex shader (no per-frame CPU work);
// GerstnerWaves evaluates the same surface on the CPU for export and tests.
class Water {
public:
    // Throws Error naming the file or field. The context must be current.
    Water(GlContext& context, const WaterDesc& desc);
    ~Water();
    Water(const Water&) = delete;
    Water& operator=(const Water&) = delete;

    // Draws into the bound framebuffer. Never throws.
    void draw(const FrameInputs& frame) const;

    void setWaves(const GerstnerWaves& waves); // throws Error when waves.validate() does
    // Replaces every setting (level, extent, colours, waves, ...): a new grid size or texture is
    // rebuilt, the rest are uniforms. The context must be current; throws Error naming the field.
    void setDesc(const WaterDesc& desc);
    const GerstnerWaves& waves() const;
    const WaterDesc& desc() const;
    std::size_t triangleCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
