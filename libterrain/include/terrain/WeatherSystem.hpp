#pragma once

#include <terrain/FogSimulation.hpp>
#include <terrain/FrameInputs.hpp>
#include <terrain/GlContext.hpp>
#include <terrain/GroundHeightQuery.hpp>
#include <terrain/RainSimulation.hpp>
#include <terrain/WeatherDesc.hpp>

#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace terrain {

// Rain and fog as instanced camera-facing billboards (depth-tested, no depth writes, blended),
// simulated on the CPU by RainSimulation and FogSimulation (seeded, frame-rate independent), plus
// the distance fog that surfaces apply while the weather is on.
class WeatherSystem {
public:
    // `ground` lets drops die on the terrain (may be empty). Throws Error naming the file or field.
    // The shaders and sprites are made now when desc.enabled, else the first time the weather
    // draws (most scenes start with it off; a failure then is logged and nothing drawn).
    WeatherSystem(GlContext& context, const WeatherDesc& desc, const glm::vec3& cameraPosition,
                  GroundHeightQuery ground = {});
    ~WeatherSystem();
    WeatherSystem(const WeatherSystem&) = delete;
    WeatherSystem& operator=(const WeatherSystem&) = delete;

    void setEnabled(bool on);
    bool enabled() const;
    // Advances the particles by dt seconds around the camera (only while enabled).
    void update(float dt, const glm::vec3& cameraPosition);
    // Draws the particles into the bound framebuffer (nothing while disabled). Never throws.
    // Only those whose billboards can reach the view are sent to the GPU; the picture is the
    // same as drawing them all.
    void draw(const FrameInputs& frame) const;
    // As draw(), but soft fog puffs drawn into their low-resolution layer (WeatherDesc::
    // fogDownsample) are left there for the caller to blend over the frame in a full-screen pass
    // it makes anyway, which costs less than the pass draw() adds for it (Scene: its post pass).
    // Returns the layer's GL texture (filtered bilinearly over the whole frame and multiplied by
    // fogLayerTint(), it is premultiplied colour with coverage in alpha), or 0 when there is none
    // this frame: then everything is drawn. The texture stays valid until the next draw.
    std::uint32_t drawLeavingFogLayer(const FrameInputs& frame) const;
    // What the fog layer's texels are multiplied by: (1, 1, 1, 1) for a layer of colour and
    // coverage; for puffs of one colour (a white sprite, as the procedural one is) the layer
    // holds their coverage alone, read in all four channels, and this is (fog colour, 1).
    glm::vec4 fogLayerTint() const;
    // How many rain drops and fog puffs the last draw() sent to the GPU (0 while disabled).
    std::size_t drawnRainDrops() const;
    std::size_t drawnFogPuffs() const;
    // The distance fog surfaces should apply now (disabled while the weather is off).
    FogState fogState() const;

    const RainSimulation& rain() const;
    const FogSimulation& fog() const;
    const WeatherDesc& desc() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace terrain
