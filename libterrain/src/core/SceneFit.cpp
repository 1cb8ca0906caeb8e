// SceneDesc::fittedTo: the defaults the island's scale set, fitted to the terrain at hand.
#include <terrain/Heightfield.hpp>
#include <terrain/IslandDesc.hpp>
#include <terrain/SceneDesc.hpp>

#include "core/DescFields.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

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

// The box of the valid samples: a DEM of an island with the sea as nodata is as big as its
// island, not as its raster.
struct Bounds {
    glm::vec3 lo;
    glm::vec3 hi;
    // Rows and columns with valid samples.
    int firstRow, lastRow, firstColumn, lastColumn;
};

Bounds validBounds(const Heightfield& field) {
    Bounds b{field.worldMin(), field.worldMax(), 0, field.height() - 1, 0, field.width() - 1};
    if (field.holeCount() == 0) {
        return b;
    }
    b = {b.lo, b.hi, field.height(), -1, field.width(), -1};
    for (int i = 0; i < field.height(); ++i) {
        for (int j = 0; j < field.width(); ++j) {
            if (!field.isHole(i, j)) {
                b.firstRow = std::min(b.firstRow, i);
                b.lastRow = std::max(b.lastRow, i);
                b.firstColumn = std::min(b.firstColumn, j);
                b.lastColumn = std::max(b.lastColumn, j);
            }
        }
    }
    const glm::vec3 a = field.position(b.firstRow, b.firstColumn);
    const glm::vec3 c = field.position(b.lastRow, b.lastColumn);
    b.lo = {a.x, field.minHeight(), a.z};
    b.hi = {c.x, field.maxHeight(), c.z};
    return b;
}

glm::vec3 frontOf(float yawDegrees, float pitchDegrees) {
    const float yaw = glm::radians(yawDegrees);
    const float pitch = glm::radians(pitchDegrees);
    return {std::cos(yaw) * std::cos(pitch), std::sin(pitch), std::sin(yaw) * std::cos(pitch)};
}

// A heightmap's camera: the whole field in view from a three-quarter pose, or, with only a
// position given, that position looking at the field's centre.
void frameHeightmap(CameraDesc& camera, const Heightfield& field, const Bounds& bounds) {
    const glm::vec3 lo = bounds.lo;
    const glm::vec3 hi = bounds.hi;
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
    // The nearest distance at which the surface is inside the field of view, vertically and
    // horizontally for a 4:3 view or a wider one: judged on a 65 x 65 grid of its valid samples,
    // with 3% to spare for what lies between them (the bounding box or sphere would stand much
    // farther off, since a DEM's peaks are not at its corners). The point looked at then moves
    // to the middle of what is seen, since the near side of a field takes more of the screen
    // than the far side; a few rounds settle it.
    const glm::vec3 front = frontOf(camera.yaw, camera.pitch);
    const glm::vec3 right = glm::normalize(glm::cross(front, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 up = glm::cross(right, front);
    const float tanHalf = std::tan(glm::radians(camera.fov) * 0.5f);
    constexpr int kGrid = 65;
    const int rows = bounds.lastRow - bounds.firstRow;
    const int columns = bounds.lastColumn - bounds.firstColumn;
    std::vector<glm::vec3> points;
    for (int a = 0; a < kGrid; ++a) {
        for (int b = 0; b < kGrid; ++b) {
            const int i = bounds.firstRow + int(std::lround(double(a) * rows / (kGrid - 1)));
            const int j = bounds.firstColumn + int(std::lround(double(b) * columns / (kGrid - 1)));
            if (!field.isHole(i, j)) {
                points.push_back(field.position(i, j));
            }
        }
    }
    glm::vec3 aim = centre;
    float distance = radius;
    for (int round = 0; round < 4; ++round) {
        distance = 0.0f;
        for (const glm::vec3& p : points) {
            const glm::vec3 q = p - aim;
            const float lateral =
                std::max(std::abs(glm::dot(q, right)) / kFramingAspect, std::abs(glm::dot(q, up)));
            distance = std::max(distance, lateral / tanHalf - glm::dot(q, front));
        }
        distance = std::max(distance * 1.03f, radius * 0.1f);
        const glm::vec3 eye = aim - front * distance;
        float lowUp = 1e30f, highUp = -1e30f, lowRight = 1e30f, highRight = -1e30f;
        for (const glm::vec3& p : points) {
            const glm::vec3 q = p - eye;
            const float depth = std::max(glm::dot(q, front), 1e-6f * distance);
            lowUp = std::min(lowUp, glm::dot(q, up) / depth);
            highUp = std::max(highUp, glm::dot(q, up) / depth);
            lowRight = std::min(lowRight, glm::dot(q, right) / depth);
            highRight = std::max(highRight, glm::dot(q, right) / depth);
        }
        aim +=
            (up * (0.5f * (lowUp + highUp)) + right * (0.5f * (lowRight + highRight))) * distance;
    }
    camera.position.resolve(aim - front * distance);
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
    const Bounds bounds = validBounds(field);
    const glm::vec3 lo = bounds.lo;
    const glm::vec3 hi = bounds.hi;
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
        frameHeightmap(c, field, bounds);
    }

    d.light.position.resolve(d.light.position.value() * k); // the sun's direction is unchanged
    scale(d.light.markerSize);

    scale(d.skybox.hazeDistance);
    scale(d.water.horizontalScale);
    d.water.depthFalloff.resolve(d.water.depthFalloff.value() / kv);
    d.water.clarity.resolve(d.water.clarity.value() / kv);
    scale(d.water.detailScale);
    scale(d.water.detailSpeed);
    d.water.foamDepth.resolve(d.water.foamDepth.value() * kv);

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
    for (Fitted<float>* f :
         {&d.weather.rainSoftDistance, &d.weather.fogSoftDistance, &d.weather.rainNearFade}) {
        scale(*f);
    }
    FogState& distance = d.weather.distanceFog;
    scale(distance.start);
    scale(distance.end);
    distance.heightFalloff.resolve(distance.heightFalloff.value() / k);

    scale(d.terrain.layerMapScale);
    aboveWater(d.terrain.coastHeight);
    aboveWater(d.terrain.snowHeight);
    return d;
}

} // namespace terrain
