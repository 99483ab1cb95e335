// Camera: the one pinhole model both renderers derive from the scene — primary rays for the
// reference, view/projection matrices (GLM, OpenGL conventions) for the raster. Pixel (i, j) covers
// [i, i+1] x [j, j+1] in continuous pixel coordinates, row 0 at the top. Depends on GLM.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glassbench/scene/scene.h"

namespace glassbench {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;  // unit length
};

class Camera {
public:
    // Throws InputError for settings no camera can have (validate_camera, the scene's one set of rules).
    explicit Camera(const CameraSettings& settings);

    int width() const { return m_width; }
    int height() const { return m_height; }
    glm::dvec3 eye() const { return m_eye; }        // after the orbit
    glm::dvec3 forward() const { return m_forward; }  // unit, towards the target
    glm::dvec3 right() const { return m_right; }      // unit, image +x
    glm::dvec3 up() const { return m_up; }            // unit, image -y (rows grow downwards)
    double tan_half_fov() const { return m_tan_half_fov; }

    // The ray through continuous pixel coordinates (x, y): (0, 0) is the top-left image corner and
    // the centre of pixel (i, j) is (i + 0.5, j + 0.5).
    Ray ray(double x, double y) const;
    // World -> eye (glm::lookAt) and eye -> clip (glm::perspective with aspect width/height).
    glm::dmat4 view() const;
    glm::dmat4 projection(double near_plane, double far_plane) const;
    // A world point's continuous pixel coordinates through the same matrices the raster uses.
    glm::dvec2 project(const glm::dvec3& world, double near_plane, double far_plane) const;

private:
    int m_width;
    int m_height;
    double m_tan_half_fov;
    double m_fov_y_rad;
    glm::dvec3 m_eye, m_target, m_forward, m_right, m_up;
};

// The directions of the n x n sub-pixel centres (x + (i + 0.5)/n, y + (j + 0.5)/n) whose camera
// rays miss the sphere: what the background shows to a grid reference at spp n*n and to a raster
// at ssaa n, pixel by pixel.
std::vector<glm::dvec3> background_directions(const Scene& scene, int n = 1);

// Eye position after rotating settings.eye by orbit_deg about the up axis through the target.
glm::dvec3 orbited_eye(const CameraSettings& settings);

}  // namespace glassbench
