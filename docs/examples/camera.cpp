// The fly camera: keys, mouse, scroll, matrices, collision with the ground.

#include "ExampleCheck.hpp"

#include <terrain/Camera.hpp>
#include <terrain/CameraDesc.hpp>
#include <terrain/GroundHeightQuery.hpp>
#include <terrain/Heightfield.hpp>
#include <terrain/IslandGenerator.hpp>
#include <terrain/Key.hpp>

#include <cmath>
#include <cstdio>

int main() {
    // [camera]
    terrain::Camera camera({.position = {0.0f, 2.0f, 0.0f}, .yaw = 90.0f, .pitch = 0.0f});
    camera.setMoveInput(1.0f, 0.0f); // held W: forward (a viewer maps its keys onto this)
    for (int frame = 0; frame < 60; ++frame) {
        camera.update(1.0f / 60.0f); // 1 s of acceleration 3: speed 3 units/s along +z
    }
    camera.processMouseMove(10.0f, 0.0f); // 10 pixels right: yaw + 1 degree
    camera.processScroll(1.0f);           // zoom in: fov 45 -> 44 degrees
    const glm::mat4 view = camera.viewMatrix();
    const glm::mat4 projection = camera.projectionMatrix(16.0f / 9.0f);
    // [camera]
    (void)view;
    (void)projection;
    example::check(std::abs(camera.speed() - 3.0f) < 1e-4f, "speed ramps at 3 units/s^2");
    example::check(camera.position().z > 1.4f && std::abs(camera.position().x) < 1e-4f,
                   "W flies along the view (+z at yaw 90)");
    example::check(std::abs(camera.yaw() - 91.0f) < 1e-4f, "0.1 degrees per pixel");
    example::check(std::abs(camera.fov() - 44.0f) < 1e-4f, "one scroll unit is 1 degree");

    const terrain::Heightfield field = terrain::generateIsland({.width = 129});
    // [camera-collision]
    // Keep the eye collisionMargin (0.2) above the terrain and the water (level -1).
    terrain::Camera walker({.collision = true});
    walker.setGroundHeightQuery([&](float x, float z) { return field.heightAt(x, z); });
    walker.setPose({6.4f, -5.0f, 6.4f}, 0.0f, 0.0f); // below ground; the next update lifts it
    walker.update(1.0f / 60.0f);
    // [camera-collision]
    example::check(walker.position().y >= field.heightAt(6.4f, 6.4f) + 0.2f - 1e-4f,
                   "collision keeps the eye above the ground");
    std::printf("camera at (%.2f, %.2f, %.2f)\n", double(camera.position().x),
                double(camera.position().y), double(camera.position().z));
    return 0;
}
