#include <terrain/Camera.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace terrain {

namespace {

constexpr glm::vec3 kWorldUp{0.0f, 1.0f, 0.0f};

float wrapDegrees(float degrees) {
    float wrapped = std::fmod(degrees, 360.0f);
    if (wrapped < 0.0f) {
        wrapped += 360.0f;
    }
    // fmod of a tiny negative value plus 360 can round to exactly 360.
    return wrapped >= 360.0f ? 0.0f : wrapped;
}

// Distance covered in time t from speed s0 with constant acceleration a (a may be negative).
float rampDistance(float s0, float a, float t) {
    return s0 * t + 0.5f * a * t * t;
}

} // namespace

Camera::Camera(const CameraDesc& desc)
    : m_desc(desc)
    , m_position(desc.position) {
    m_desc.validate();
    m_yaw = wrapDegrees(desc.yaw);
    m_pitch = desc.pitch;
    m_fov = desc.fov;
    updateVectors();
}

void Camera::setMoveInput(float forward, float right) {
    // NaN from a broken input device would poison the position for good; treat it as no input.
    m_inputForward = std::isfinite(forward) ? std::clamp(forward, -1.0f, 1.0f) : 0.0f;
    m_inputRight = std::isfinite(right) ? std::clamp(right, -1.0f, 1.0f) : 0.0f;
}

void Camera::processMouseMove(float dx, float dy) {
    if (!std::isfinite(dx) || !std::isfinite(dy)) {
        return;
    }
    m_yaw = wrapDegrees(m_yaw + dx * m_desc.mouseSensitivity);
    m_pitch = std::clamp(m_pitch - dy * m_desc.mouseSensitivity, -m_desc.maxPitch, m_desc.maxPitch);
    updateVectors();
}

void Camera::processScroll(float dy) {
    if (std::isfinite(dy)) {
        setFov(m_fov - dy * m_desc.zoomStep);
    }
}

void Camera::update(float dt) {
    if (!(dt > 0.0f) || !std::isfinite(dt)) {
        return;
    }
    const glm::vec3 input = m_inputForward * m_front + m_inputRight * m_right;
    const float inputLength = glm::length(input);
    float distance = 0.0f;
    if (inputLength > 1e-6f) {
        m_moveDir = input / inputLength;
        const float maxSpeed = m_desc.maxSpeed;
        const float accel = m_desc.acceleration;
        m_speed = std::min(m_speed, maxSpeed);
        // Piecewise exact: ramp up until max speed, then cruise.
        const float rampTime = (maxSpeed - m_speed) / accel;
        if (dt < rampTime) {
            distance = rampDistance(m_speed, accel, dt);
            m_speed += accel * dt;
        } else {
            distance = rampDistance(m_speed, accel, rampTime) + maxSpeed * (dt - rampTime);
            m_speed = maxSpeed;
        }
    } else if (m_speed > 0.0f) {
        const float decel = m_desc.deceleration;
        const float stopTime = m_speed / decel;
        if (dt < stopTime) {
            distance = rampDistance(m_speed, -decel, dt);
            m_speed -= decel * dt;
        } else {
            distance = rampDistance(m_speed, -decel, stopTime);
            m_speed = 0.0f;
        }
    }
    m_position += m_moveDir * distance;
    applyCollision();
}

void Camera::setGroundHeightQuery(GroundHeightQuery query) {
    m_ground = std::move(query);
}

glm::mat4 Camera::viewMatrix() const {
    return glm::lookAt(m_position, m_position + m_front, m_up);
}

glm::mat4 Camera::projectionMatrix(float aspect) const {
    const float safeAspect = (aspect > 0.0f && std::isfinite(aspect)) ? aspect : 1.0f;
    return glm::perspective(glm::radians(m_fov), safeAspect, m_desc.nearPlane.value(),
                            m_desc.farPlane.value());
}

void Camera::setPosition(const glm::vec3& position) {
    m_position = position;
}

void Camera::setYaw(float degrees) {
    if (std::isfinite(degrees)) {
        m_yaw = wrapDegrees(degrees);
        updateVectors();
    }
}

void Camera::setPitch(float degrees) {
    if (std::isfinite(degrees)) {
        m_pitch = std::clamp(degrees, -m_desc.maxPitch, m_desc.maxPitch);
        updateVectors();
    }
}

void Camera::setFov(float degrees) {
    if (std::isfinite(degrees)) {
        m_fov = std::clamp(degrees, m_desc.minFov, m_desc.maxFov);
    }
}

void Camera::setPose(const glm::vec3& position, float yawDegrees, float pitchDegrees) {
    setPosition(position);
    setYaw(yawDegrees);
    setPitch(pitchDegrees);
}

void Camera::updateVectors() {
    const float yaw = glm::radians(m_yaw);
    const float pitch = glm::radians(m_pitch);
    m_front = glm::normalize(glm::vec3(std::cos(yaw) * std::cos(pitch), std::sin(pitch),
                                       std::sin(yaw) * std::cos(pitch)));
    m_right = glm::normalize(glm::cross(m_front, kWorldUp));
    m_up = glm::normalize(glm::cross(m_right, m_front));
}

void Camera::applyCollision() {
    if (!m_desc.collision) {
        return;
    }
    float floor = m_desc.waterLevel;
    if (m_ground) {
        const float ground = m_ground(m_position.x, m_position.z);
        if (std::isfinite(ground)) {
            floor = std::max(floor, ground);
        }
    }
    // Only the height is corrected, so the camera slides along the surface instead of stopping.
    m_position.y = std::max(m_position.y, floor + m_desc.collisionMargin);
}

} // namespace terrain
