// SceneDesc::fittedTo: the defaults the island's scale set, fitted to the terrain at hand.
#include <terrain/Heightfield.hpp>
#include <terrain/IslandDesc.hpp>
#include <terrain/SceneDesc.hpp>

#include "core/DescFields.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace terrain {

namespace {

// The island's numbers these fits are relative to: 12.8 units wide, heights up to 2.6 over the
// water at -1, so 3.6 units of relief above the water.
constexpr float kIslandRelief = 3.6f;
constexpr float kIslandWater = -1.0f;
// The pose that frames a heightmap: the reference's yaw (from the -x, -z corner, the sun behind
// the eye) looking down more steeply, so a wide field shows its shape.
constexpr float kFramingYaw = 45.0f;
constexpr float kFramingPitch = -35.0f;
// The narrowest view the framing keeps the whole field in (width / height).
constexpr float kFramingAspect = 4.0f / 3.0f;

// Resolves every Fitted field to the value it has now: what SceneDesc::pinned does.
struct Pin {
    template <class T>
    void field(const char*, Fitted<T>& value, const char*) {
        value.resolve(value.value());
    }
    template <class T>
    void field(const char*, T&, const char*) {}
    template <class T>
    void object(const char*, T& value, const char*) {
        detail::describe(*this, value);
    }
    template <class T>
    void objectArray(const char*, std::vector<T>& values, const char*) {
        for (T& v : values) {
            detail::describe(*this, v);
        }
    }
};

glm::vec3 frontOf(float yawDegrees, float pitchDegrees) {
    const float yaw = glm::radians(yawDegrees);
    const float pitch = glm::radians(pitchDegrees);
    return {std::cos(yaw) * std::cos(pitch), std::sin(pitch), std::sin(yaw) * std::cos(pitch)};
}

// A heightmap's camera: the whole field in view from a three-quarter pose, or, with only a
// position given, that position looking at the field's centre.
void frameHeightmap(CameraDesc& camera, const Heightfield& field) {
    const glm::vec3 lo = field.worldMin();
    const glm::vec3 hi = field.worldMax();
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = 0.5f * glm::length(hi - lo);
    if (camera.position.given() && !camera.yaw.given() && !camera.pitch.given()) {
        const glm::vec3 to = centre - camera.position.value();
        const float flat = std::sqrt(to.x * to.x + to.z * to.z);
        camera.yaw.resolve(glm::degrees(std::atan2(to.z, to.x)));
        camera.pitch.resolve(
            std::clamp(glm::degrees(std::atan2(to.y, flat)), -camera.maxPitch, camera.maxPitch));
        return;
    }
    camera.yaw.resolve(kFramingYaw);
    camera.pitch.resolve(kFramingPitch);
    // The nearest distance from the centre at which the surface is inside the field of view,
    // vertically and horizontally for a 4:3 view or a wider one: judged on a 33 x 33 grid of its
    // samples, with 3% to spare for what lies between them. The bounding box or sphere would
    // stand much farther off, since a DEM's peaks are not at its corners.
    const glm::vec3 front = frontOf(camera.yaw, camera.pitch);
    const glm::vec3 right = glm::normalize(glm::cross(front, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, front);
    const float tanHalf = std::tan(glm::radians(camera.fov) * 0.5f);
    float distance = 0.0f;
    constexpr int kGrid = 33;
    for (int a = 0; a < kGrid; ++a) {
        for (int b = 0; b < kGrid; ++b) {
            const int i = int(std::lround(double(a) * (field.height() - 1) / (kGrid - 1)));
            const int j = int(std::lround(double(b) * (field.width() - 1) / (kGrid - 1)));
            const glm::vec3 q = field.position(i, j) - centre;
            const float lateral =
                std::max(std::abs(glm::dot(q, right)) / kFramingAspect, std::abs(glm::dot(q, up)));
            distance = std::max(distance, lateral / tanHalf - glm::dot(q, front));
        }
    }
    distance = std::max(distance * 1.03f, radius * 0.1f);
    camera.position.resolve(centre - front * distance);
}

} // namespace

SceneDesc SceneDesc::pinned() const {
    SceneDesc d = *this;
    Pin pin;
    detail::describe(pin, d);
    return d;
}

SceneDesc SceneDesc::fittedTo(const Heightfield& field) const {
    SceneDesc d = *this;
    const glm::vec3 lo = field.worldMin();
    const glm::vec3 hi = field.worldMax();
    // Horizontal scale against the island: exactly 1 for the default island, whose extent is
    // (257 - 1) * (12.8 / 256) = 12.8 in float arithmetic too.
    const float k = std::max(hi.x - lo.x, hi.z - lo.z) / IslandDesc::kDefaultWorldSize;
    auto scale = [k](Fitted<float>& f) { f.resolve(f.value() * k); };

    d.water.level.resolve(field.georeference() ? 0.0f : d.water.level.value());
    const float waterLevel = d.water.level;
    // Relief above the water against the island's; a field wholly under water uses its own
    // range, and a flat one the island's proportions (no "top" to put snow on).
    const float own = hi.y - lo.y;
    float relief = hi.y - waterLevel;
    if (!(own > 0.0f)) {
        relief = kIslandRelief * k;
    } else if (!(relief > 0.0f)) {
        relief = own;
    }
    const float kv = relief / kIslandRelief;
    auto aboveWater = [&](Fitted<float>& f) {
        f.resolve(waterLevel + (f.value() - kIslandWater) / kIslandRelief * relief);
    };

    CameraDesc& c = d.camera;
    for (Fitted<float>* f : {&c.maxSpeed, &c.acceleration, &c.deceleration, &c.nearPlane,
                             &c.farPlane, &c.collisionMargin}) {
        scale(*f);
    }
    if (terrain.heightmap.empty()) {
        // The island keeps the reference's pose, scaled with it.
        c.position.resolve(c.position.value() * k);
        c.yaw.resolve(c.yaw.value());
        c.pitch.resolve(c.pitch.value());
    } else {
        frameHeightmap(c, field);
    }

    d.light.position.resolve(d.light.position.value() * k); // the sun's direction is unchanged
    scale(d.light.markerSize);

    scale(d.water.horizontalScale);
    d.water.depthFalloff.resolve(d.water.depthFalloff.value() / kv);
    d.water.clarity.resolve(d.water.clarity.value() / kv);

    RainDesc& rain = d.weather.rain;
    rain.spawnHeight.resolve(waterLevel + (rain.spawnHeight.value() - kIslandWater) * k);
    for (Fitted<float>* f : {&rain.spawnHeightJitter, &rain.radius, &rain.speed,
                             &rain.groundQueryStep, &rain.pointSizeScale}) {
        scale(*f);
    }
    FogDesc& fog = d.weather.fog;
    for (Fitted<float>* f :
         {&fog.radius, &fog.heightAboveWater, &fog.maxDriftSpeed, &fog.worldSize}) {
        scale(*f);
    }
    FogState& distance = d.weather.distanceFog;
    scale(distance.start);
    scale(distance.end);
    distance.heightFalloff.resolve(distance.heightFalloff.value() / k);

    aboveWater(d.terrain.coastHeight);
    aboveWater(d.terrain.snowHeight);
    return d;
}

} // namespace terrain
