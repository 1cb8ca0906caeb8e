#include <terrain/Camera.hpp>
#include <terrain/Error.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <string>

namespace terrain {
namespace {

constexpr float kFrame = 1.0f / 120.0f;

// Advances `camera` by `seconds` in steps of at most `step`.
void run(Camera& camera, float seconds, float step = kFrame) {
    while (seconds > 1e-7f) {
        const float dt = std::min(step, seconds);
        camera.update(dt);
        seconds -= dt;
    }
}

std::string validationMessage(const CameraDesc& desc) {
    try {
        desc.validate();
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

TEST(CameraTest, DefaultsAreTheReferenceCamera) {
    const Camera camera;
    EXPECT_EQ(camera.position(), glm::vec3(-3.0f, 3.0f, -3.0f));
    EXPECT_FLOAT_EQ(camera.yaw(), 45.0f);
    EXPECT_FLOAT_EQ(camera.pitch(), -10.0f);
    EXPECT_FLOAT_EQ(camera.fov(), 45.0f);
    EXPECT_FLOAT_EQ(camera.nearPlane(), 0.1f);
    EXPECT_FLOAT_EQ(camera.farPlane(), 100.0f);
    EXPECT_FLOAT_EQ(camera.speed(), 0.0f);
}

TEST(CameraTest, StartPoseLooksTowardTheOrigin) {
    const Camera camera;
    const glm::vec3 front = camera.front();
    const glm::vec3 toOrigin = glm::normalize(-camera.position());
    // Horizontally the view points straight at the origin ...
    const glm::vec2 frontXz = glm::normalize(glm::vec2(front.x, front.z));
    const glm::vec2 toOriginXz = glm::normalize(glm::vec2(toOrigin.x, toOrigin.z));
    EXPECT_GT(glm::dot(frontXz, toOriginXz), 0.99999f);
    // ... and tilted 10 degrees down: the origin itself is 35.3 degrees down, 25.3 degrees off
    // the view axis, just below the 22.5 degree half fov, as in the reference's first frame.
    EXPECT_NEAR(glm::degrees(std::asin(front.y)), -10.0f, 1e-4f);
    const float angle = glm::degrees(std::acos(glm::dot(front, toOrigin)));
    EXPECT_NEAR(angle, glm::degrees(std::atan(1.0f / std::sqrt(2.0f))) - 10.0f, 1e-3f);
    // The origin projects onto the vertical centre line of the viewport.
    const glm::vec4 clip = camera.projectionMatrix(800.0f / 600.0f) * camera.viewMatrix() *
                           glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    ASSERT_GT(clip.w, 0.0f);
    EXPECT_LT(std::abs(clip.x / clip.w), 1e-5f);
    EXPECT_LT(clip.y / clip.w, 0.0f);
}

TEST(CameraTest, BasisIsOrthonormalAndViewLooksDownMinusZ) {
    Camera camera;
    camera.setPose({1.0f, 2.0f, 3.0f}, 123.0f, 37.0f);
    EXPECT_NEAR(glm::length(camera.front()), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(camera.right()), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(camera.up()), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(camera.front(), camera.right()), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(camera.front(), camera.up()), 0.0f, 1e-6f);
    EXPECT_NEAR(camera.right().y, 0.0f, 1e-6f);
    const glm::vec4 ahead = camera.viewMatrix() * glm::vec4(camera.position() + camera.front(), 1);
    EXPECT_NEAR(ahead.x, 0.0f, 1e-5f);
    EXPECT_NEAR(ahead.y, 0.0f, 1e-5f);
    EXPECT_NEAR(ahead.z, -1.0f, 1e-5f);
}

TEST(CameraTest, ReachesMaxSpeedAfterMaxSpeedOverAcceleration) {
    const CameraDesc desc;
    const float rampTime = desc.maxSpeed / desc.acceleration; // 10/3 s
    Camera camera(desc);
    const glm::vec3 start = camera.position();
    const glm::vec3 front = camera.front();
    camera.setMoveInput(1.0f, 0.0f);
    run(camera, rampTime - 0.05f);
    EXPECT_LT(camera.speed(), desc.maxSpeed);
    EXPECT_NEAR(camera.speed(), desc.acceleration * (rampTime - 0.05f), 1e-3f);
    run(camera, 0.05f);
    EXPECT_NEAR(camera.speed(), desc.maxSpeed, 1e-3f);
    // Distance of a linear ramp: v_max * t / 2, along the view direction.
    const glm::vec3 moved = camera.position() - start;
    EXPECT_NEAR(glm::length(moved), 0.5f * desc.maxSpeed * rampTime, 1e-3f);
    EXPECT_GT(glm::dot(glm::normalize(moved), front), 0.99999f);
    run(camera, 1.0f);
    EXPECT_FLOAT_EQ(camera.speed(), desc.maxSpeed);
}

TEST(CameraTest, StopsAfterMaxSpeedOverDeceleration) {
    const CameraDesc desc;
    const float stopTime = desc.maxSpeed / desc.deceleration; // 2 s
    Camera camera(desc);
    camera.setMoveInput(0.0f, 1.0f);
    run(camera, desc.maxSpeed / desc.acceleration + 0.5f);
    ASSERT_FLOAT_EQ(camera.speed(), desc.maxSpeed);
    const glm::vec3 released = camera.position();
    camera.setMoveInput(0.0f, 0.0f);
    run(camera, stopTime - 0.05f);
    EXPECT_GT(camera.speed(), 0.0f);
    EXPECT_NEAR(camera.speed(), desc.deceleration * 0.05f, 1e-3f);
    run(camera, 0.05f + kFrame);
    EXPECT_EQ(camera.speed(), 0.0f);
    // Coasting distance v_max^2 / (2 deceleration), along the last input direction (right).
    const glm::vec3 coasted = camera.position() - released;
    EXPECT_NEAR(glm::length(coasted), desc.maxSpeed * desc.maxSpeed / (2.0f * desc.deceleration),
                1e-3f);
    EXPECT_GT(glm::dot(glm::normalize(coasted), camera.right()), 0.99999f);
    const glm::vec3 rest = camera.position();
    run(camera, 1.0f);
    EXPECT_EQ(camera.position(), rest);
}

TEST(CameraTest, DiagonalInputIsAsFastAsStraight) {
    Camera straight;
    Camera diagonal;
    straight.setMoveInput(1.0f, 0.0f);
    diagonal.setMoveInput(1.0f, 1.0f);
    for (int i = 0; i < 300; ++i) {
        straight.update(kFrame);
        diagonal.update(kFrame);
        ASSERT_FLOAT_EQ(straight.speed(), diagonal.speed());
    }
    const float straightDistance = glm::length(straight.position() - CameraDesc{}.position.value());
    const float diagonalDistance = glm::length(diagonal.position() - CameraDesc{}.position.value());
    EXPECT_NEAR(diagonalDistance, straightDistance, 1e-4f);
    // And it really is diagonal: 45 degrees between front and right.
    const glm::vec3 dir = glm::normalize(diagonal.position() - CameraDesc{}.position.value());
    EXPECT_NEAR(glm::dot(dir, diagonal.front()), std::sqrt(0.5f), 1e-4f);
    EXPECT_NEAR(glm::dot(dir, diagonal.right()), std::sqrt(0.5f), 1e-4f);
}

TEST(CameraTest, MouseLookUsesSensitivityAndClampsPitch) {
    Camera camera;
    camera.processMouseMove(100.0f, 50.0f); // right and down
    EXPECT_NEAR(camera.yaw(), 45.0f + 100.0f * 0.1f, 1e-4f);
    EXPECT_NEAR(camera.pitch(), -10.0f - 50.0f * 0.1f, 1e-4f);
    camera.processMouseMove(0.0f, -1e6f);
    EXPECT_FLOAT_EQ(camera.pitch(), 89.0f);
    EXPECT_NEAR(camera.front().y, std::sin(glm::radians(89.0f)), 1e-6f);
    camera.processMouseMove(0.0f, 1e6f);
    EXPECT_FLOAT_EQ(camera.pitch(), -89.0f);
    camera.setPitch(95.0f);
    EXPECT_FLOAT_EQ(camera.pitch(), 89.0f);
    // Yaw wraps instead of growing without bound.
    camera.setYaw(-90.0f);
    EXPECT_FLOAT_EQ(camera.yaw(), 270.0f);
    camera.processMouseMove(3600.0f + 900.0f, 0.0f);
    EXPECT_NEAR(camera.yaw(), 0.0f, 1e-3f);
}

TEST(CameraTest, ScrollZoomStaysWithinFovLimits) {
    Camera camera;
    camera.processScroll(1.0f);
    EXPECT_FLOAT_EQ(camera.fov(), 44.0f);
    camera.processScroll(-3.0f);
    EXPECT_FLOAT_EQ(camera.fov(), 45.0f);
    camera.processScroll(1000.0f);
    EXPECT_FLOAT_EQ(camera.fov(), 1.0f);
    camera.processScroll(-1000.0f);
    EXPECT_FLOAT_EQ(camera.fov(), 45.0f);
    // The projection follows the fov: y scale = 1 / tan(fov / 2).
    camera.setFov(30.0f);
    EXPECT_NEAR(camera.projectionMatrix(2.0f)[1][1], 1.0f / std::tan(glm::radians(15.0f)), 1e-4f);
    EXPECT_NEAR(camera.projectionMatrix(2.0f)[0][0], 0.5f / std::tan(glm::radians(15.0f)), 1e-4f);
    // A degenerate viewport does not produce NaNs.
    EXPECT_TRUE(std::isfinite(camera.projectionMatrix(0.0f)[0][0]));
}

TEST(CameraTest, MovementDoesNotDependOnFrameRate) {
    // Hold input across the end of the ramp, then release across the stop: every phase change
    // falls inside some step, which exact integration handles.
    for (const float step : {1.0f / 30.0f, 1.0f / 144.0f, 0.7f}) {
        Camera coarse;
        Camera fine;
        coarse.setMoveInput(1.0f, 0.5f);
        fine.setMoveInput(1.0f, 0.5f);
        coarse.update(4.2f);
        run(fine, 4.2f, step);
        EXPECT_NEAR(glm::length(coarse.position() - fine.position()), 0.0f, 1e-3f) << step;
        EXPECT_NEAR(coarse.speed(), fine.speed(), 1e-4f) << step;
        coarse.setMoveInput(0.0f, 0.0f);
        fine.setMoveInput(0.0f, 0.0f);
        coarse.update(1.3f);
        run(fine, 1.3f, step);
        EXPECT_NEAR(glm::length(coarse.position() - fine.position()), 0.0f, 1e-3f) << step;
        coarse.update(3.0f);
        run(fine, 3.0f, step);
        EXPECT_NEAR(glm::length(coarse.position() - fine.position()), 0.0f, 1e-3f) << step;
        EXPECT_EQ(coarse.speed(), 0.0f);
        EXPECT_EQ(fine.speed(), 0.0f);
    }
}

TEST(CameraTest, CollisionKeepsTheMarginAboveGroundAndWater) {
    CameraDesc desc;
    desc.collision = true;
    desc.position = {0.0f, 3.0f, 0.0f};
    desc.pitch = -80.0f; // dive
    Camera camera(desc);
    const auto ground = [](float x, float z) { return 0.5f + 0.5f * std::sin(x) * std::cos(z); };
    camera.setGroundHeightQuery(ground);
    camera.setMoveInput(1.0f, 0.0f);
    bool touched = false;
    for (int i = 0; i < 600; ++i) {
        camera.update(kFrame);
        const glm::vec3 p = camera.position();
        const float floor = std::max(desc.waterLevel, ground(p.x, p.z)) + desc.collisionMargin;
        ASSERT_GE(p.y, floor - 1e-5f) << "frame " << i;
        touched = touched || p.y < floor + 1e-4f;
    }
    EXPECT_TRUE(touched); // the dive did reach the ground, so the check above was exercised
    // Without a ground query the water level still holds.
    camera.setGroundHeightQuery({});
    camera.setPose({0.0f, 0.0f, 0.0f}, 0.0f, -89.0f);
    run(camera, 2.0f);
    EXPECT_NEAR(camera.position().y, desc.waterLevel + desc.collisionMargin, 1e-5f);
    // Collision off (the default): the same dive goes through the water.
    Camera noCollision(CameraDesc{.position = {0.0f, 0.0f, 0.0f}, .pitch = -80.0f});
    noCollision.setMoveInput(1.0f, 0.0f);
    run(noCollision, 2.0f);
    EXPECT_LT(noCollision.position().y, desc.waterLevel);
}

TEST(CameraTest, SetPoseIsExact) {
    Camera camera;
    camera.setPose({5.0f, 6.0f, 7.0f}, 200.0f, -30.0f);
    EXPECT_EQ(camera.position(), glm::vec3(5.0f, 6.0f, 7.0f));
    EXPECT_FLOAT_EQ(camera.yaw(), 200.0f);
    EXPECT_FLOAT_EQ(camera.pitch(), -30.0f);
    EXPECT_NEAR(camera.front().x, std::cos(glm::radians(200.0f)) * std::cos(glm::radians(30.0f)),
                1e-6f);
}

TEST(CameraTest, ValidateNamesTheField) {
    EXPECT_EQ(validationMessage(CameraDesc{.maxSpeed = -1.0f}),
              "camera.maxSpeed must be > 0, got -1");
    EXPECT_EQ(validationMessage(CameraDesc{.acceleration = 0.0f}),
              "camera.acceleration must be > 0, got 0");
    EXPECT_NE(validationMessage(CameraDesc{.pitch = 90.0f}).find("camera.pitch"),
              std::string::npos);
    EXPECT_NE(validationMessage(CameraDesc{.fov = 50.0f}).find("camera.fov"), std::string::npos);
    EXPECT_NE(
        validationMessage(CameraDesc{.nearPlane = 1.0f, .farPlane = 0.5f}).find("camera.farPlane"),
        std::string::npos);
    EXPECT_NE(validationMessage(CameraDesc{.yaw = NAN}).find("camera.yaw must be finite"),
              std::string::npos);
    EXPECT_EQ(validationMessage(CameraDesc{}), "");
    EXPECT_THROW(Camera(CameraDesc{.deceleration = -5.0f}), Error);
}

} // namespace
} // namespace terrain
