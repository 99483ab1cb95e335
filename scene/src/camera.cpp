#include "glassbench/scene/camera.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "glassbench/core/error.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

glm::dvec3 orbited_eye(const CameraSettings& s) {
    // Rodrigues' rotation of (eye - target) about the unit up axis.
    const double a = glm::radians(s.orbit_deg);
    const glm::dvec3 k = glm::normalize(s.up);
    const glm::dvec3 v = s.eye - s.target;
    const glm::dvec3 r = v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1.0 - std::cos(a));
    return s.target + r;
}

Camera::Camera(const CameraSettings& s)
    : m_width(s.width), m_height(s.height), m_tan_half_fov(std::tan(glm::radians(s.fov_y) * 0.5)),
      m_fov_y_rad(glm::radians(s.fov_y)), m_eye(orbited_eye(s)), m_target(s.target) {
    validate_camera(s, "camera");
    m_forward = glm::normalize(m_target - m_eye);
    m_right = glm::normalize(glm::cross(m_forward, s.up));
    m_up = glm::cross(m_right, m_forward);
}

Ray Camera::ray(double x, double y) const {
    const double aspect = static_cast<double>(m_width) / m_height;
    const double ndc_x = 2.0 * x / m_width - 1.0;
    const double ndc_y = 1.0 - 2.0 * y / m_height;
    const glm::dvec3 d = m_forward + (ndc_x * m_tan_half_fov * aspect) * m_right + (ndc_y * m_tan_half_fov) * m_up;
    return Ray{m_eye, glm::normalize(d)};
}

glm::dmat4 Camera::view() const { return glm::lookAt(m_eye, m_target, m_up); }

glm::dmat4 Camera::projection(double near_plane, double far_plane) const {
    return glm::perspective(m_fov_y_rad, static_cast<double>(m_width) / m_height, near_plane, far_plane);
}

glm::dvec2 Camera::project(const glm::dvec3& world, double near_plane, double far_plane) const {
    const glm::dvec4 clip = projection(near_plane, far_plane) * view() * glm::dvec4(world, 1.0);
    const double ndc_x = clip.x / clip.w;
    const double ndc_y = clip.y / clip.w;
    return {(ndc_x + 1.0) * 0.5 * m_width, (1.0 - ndc_y) * 0.5 * m_height};
}

std::vector<glm::dvec3> background_directions(const Scene& scene, int n) {
    const Camera camera(scene.camera);
    const glm::dvec3 c = scene.sphere().center;
    const double r2 = scene.sphere().radius * scene.sphere().radius;
    std::vector<glm::dvec3> out;
    for (int y = 0; y < camera.height(); ++y)
        for (int x = 0; x < camera.width(); ++x)
            for (int s = 0; s < n * n; ++s) {
                const Ray ray = camera.ray(x + (s % n + 0.5) / n, y + (s / n + 0.5) / n);
                // The ray misses when the sphere's centre is farther than r from the line, or the
                // closest approach lies behind the eye (the eye is outside the sphere).
                const glm::dvec3 f = c - ray.origin;
                const double along = glm::dot(f, ray.direction);
                const double miss2 = glm::dot(f, f) - along * along;
                if (along < 0.0 || miss2 > r2) out.push_back(ray.direction);
            }
    return out;
}

}  // namespace glassbench
