#pragma once

#include <terrain/CameraDesc.hpp>
#include <terrain/GroundHeightQuery.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace terrain {

// The reference engine's smooth fly camera: mouse look (yaw/pitch), scroll zoom (fov), and
// WASD flight with a scalar speed that ramps linearly.
//
// Movement model (per update(dt), integrated exactly, so N steps of dt/N equal one step of dt
// while input and orientation stay the same):
//   input held (non-zero):  direction d = normalize(forward * front + right * right());
//                           speed s rises at `acceleration` until `maxSpeed`;
//   no input:               d is kept, s falls at `deceleration` until 0.
// So from rest, max speed is reached after maxSpeed / acceleration seconds (10/3 s by default)
// and from max speed the camera stops after maxSpeed / deceleration seconds (2 s), having coasted
// maxSpeed^2 / (2 deceleration) units (10). Diagonal input is as fast as straight input because
// only the direction of the input is used. Flight follows the view (pitch included), as the
// reference does.
//
// No call throws except construction (through CameraDesc::validate).
class Camera {
public:
    // A camera at the desc's pose; throws Error when the desc is invalid.
    explicit Camera(const CameraDesc& desc = {});

    // Held movement input, each axis in [-1, 1] (forward = W - S, right = D - A). Kept until the
    // next call; only its direction matters. Values outside [-1, 1] are clamped.
    void setMoveInput(float forward, float right);
    // Mouse look from a cursor move in pixels, window convention (dx > 0: right, dy > 0: down).
    // Yaw += dx * sensitivity, pitch -= dy * sensitivity, pitch clamped to +-maxPitch.
    void processMouseMove(float dx, float dy);
    // Scroll zoom: fov -= dy * zoomStep, clamped to [minFov, maxFov] (dy > 0: zoom in).
    void processScroll(float dy);
    // Advances the movement by dt seconds (dt <= 0 or not finite: no change).
    void update(float dt);

    // Ground height for collision (used only when CameraDesc::collision is true). Empty: none.
    void setGroundHeightQuery(GroundHeightQuery query);

    glm::vec3 position() const { return m_position; } // eye position, world units
    glm::vec3 front() const { return m_front; }       // unit view direction
    glm::vec3 up() const { return m_up; }             // unit up, orthogonal to front and right
    glm::vec3 right() const { return m_right; }       // unit right = normalize(front x +Y)
    // Current velocity, units/s (direction of the last input times the current speed).
    glm::vec3 velocity() const { return m_moveDir * m_speed; }
    float speed() const { return m_speed; } // current speed, units/s (starts at 0)

    // World-to-view matrix (right-handed, looking down -Z in view space).
    glm::mat4 viewMatrix() const;
    // OpenGL clip-space projection (depth -1..1) for width/height `aspect`; aspect <= 0 or not
    // finite falls back to 1, since per-frame calls never throw.
    glm::mat4 projectionMatrix(float aspect) const;

    float yaw() const { return m_yaw; }                  // degrees in [0, 360)
    float pitch() const { return m_pitch; }              // degrees in [-maxPitch, maxPitch]
    float fov() const { return m_fov; }                  // vertical field of view, degrees
    float nearPlane() const { return m_desc.nearPlane; } // units
    float farPlane() const { return m_desc.farPlane; }   // units
    const CameraDesc& desc() const { return m_desc; }

    void setPosition(const glm::vec3& position); // units; no collision applied
    void setYaw(float degrees);                  // wrapped into [0, 360)
    void setPitch(float degrees);                // clamped to +-maxPitch
    void setFov(float degrees);                  // clamped to [minFov, maxFov]
    // Scripted cameras and recorded paths: sets position and orientation at once. Speed is kept;
    // call stop() as well to drop it.
    void setPose(const glm::vec3& position, float yawDegrees, float pitchDegrees);
    // Drops the speed to 0 at once (held input still accelerates on the next update).
    void stop() { m_speed = 0.0f; }

private:
    void updateVectors();
    void applyCollision();

    CameraDesc m_desc;
    GroundHeightQuery m_ground;
    glm::vec3 m_position;
    glm::vec3 m_front{1.0f, 0.0f, 0.0f};
    glm::vec3 m_up{0.0f, 1.0f, 0.0f};
    glm::vec3 m_right{0.0f, 0.0f, 1.0f};
    glm::vec3 m_moveDir{0.0f}; // unit direction of the last non-zero input (or zero)
    float m_speed = 0.0f;
    float m_yaw = 0.0f;
    float m_pitch = 0.0f;
    float m_fov = 45.0f;
    float m_inputForward = 0.0f;
    float m_inputRight = 0.0f;
};

} // namespace terrain
