#include "glassbench/experiments/failure_scenes.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/core/error.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

namespace {

namespace fs = std::filesystem;

// The camera's right: where a neighbour or a move stays in view.
glm::dvec3 camera_right(const Scene& s) {
    return glm::normalize(glm::cross(s.camera.target - orbited_eye(s.camera), s.camera.up));
}

Scene moved_object(const Scene& base, double environment_radii, double radii) {
    Scene s = nearby_environment_placement(base, environment_radii);
    const glm::dvec3 shift = radii * s.sphere().radius * camera_right(s);
    s.sphere().center += shift;
    s.camera.eye += shift;
    s.camera.target += shift;
    return s;
}

Scene with_neighbour(const Scene& base, double gap) {
    Scene s = base;
    ObjectSettings chrome = s.objects.front();
    chrome.shape = ShapeKind::sphere;
    chrome.material = MaterialSettings{};
    chrome.material.kind = MaterialKind::mirror;
    chrome.material.ior_outside = s.material().ior_outside;
    const glm::dvec3 behind = glm::normalize(s.camera.target - orbited_eye(s.camera));
    chrome.sphere.center += (2.0 + gap) * s.sphere().radius * glm::normalize(camera_right(s) + behind);
    s.objects.push_back(chrome);
    s.objects_listed = true;
    return s;
}

// The glass as a closed mesh at the sphere's place, scaled by its radius (the shipped meshes are
// about 2 units across, as the unit sphere is).
Scene with_mesh(const Scene& base, const std::string& file, const glm::dvec3& rotate_deg) {
    Scene s = base;
    ObjectSettings& o = s.objects.front();
    o.shape = ShapeKind::mesh;
    o.mesh.file = fs::absolute(file).lexically_normal().string();
    o.mesh.transform.translate = o.sphere.center;
    o.mesh.transform.scale = glm::dvec3(o.sphere.radius);
    o.mesh.transform.rotate_deg = rotate_deg;
    s.objects_listed = true;
    return s;
}

// A number of sphere radii in [lo, kMaxFailureRadii] ((lo, ...] when lo_open); `what` names the range.
double number_in(const nlohmann::json& value, double lo, bool lo_open, const std::string& what) {
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < lo ||
        (lo_open && value.get<double>() == lo) || value.get<double>() > kMaxFailureRadii)
        throw InputError(fmt::format("expected {}, got {}", what, value.dump()));
    return value.get<double>();
}

Scene shaped(const Scene& base, const nlohmann::json& value, const FailureAxisSettings& settings) {
    if (value == "sphere") return base;
    std::string file;
    glm::dvec3 rotate{0.0};
    if (value.is_string()) {
        file = value.get<std::string>();
    } else if (value.is_object() && value.contains("file") && value["file"].is_string()) {
        file = value["file"].get<std::string>();
        for (const auto& item : value.items())
            if (item.key() != "file" && item.key() != "rotate_deg") throw InputError("unknown field \"" + item.key() + "\"");
        if (value.contains("rotate_deg")) {
            const auto& r = value["rotate_deg"];
            if (!r.is_array() || r.size() != 3) throw InputError("rotate_deg: expected [x, y, z] in degrees");
            for (int k = 0; k < 3; ++k) {
                if (!r[k].is_number() || !(std::abs(r[k].get<double>()) <= 360.0))
                    throw InputError(fmt::format("expected rotate_deg in [-360, 360] degrees, got {}", r[k].dump()));
                rotate[k] = r[k].get<double>();
            }
        }
    }
    if (file.empty()) throw InputError("expected \"sphere\", a mesh file or {\"file\", \"rotate_deg\"}, got " + value.dump());
    return with_mesh(base, (fs::path(settings.base_dir) / file).string(), rotate);
}

Scene varied(const Scene& base, const std::string& axis, const nlohmann::json& value, const FailureAxisSettings& settings) {
    if (base.objects.front().shape != ShapeKind::sphere) throw InputError("the failure axes start from a sphere as objects[0]");
    if (axis == "distance") {
        if (value == "infinite") {
            Scene s = base;
            s.environment.distance = std::numeric_limits<double>::infinity();
            s.environment.center = glm::dvec3(0.0);
            return s;
        }
        return nearby_environment_placement(base, number_in(value, 1.0, true, "\"infinite\" or sphere radii in (1, 1e6]"));
    }
    if (axis == "offset") {
        if (!environment_radii_ok(settings.offset_distance))
            throw InputError(fmt::format("expected an offset_distance in (1, 1e6] sphere radii, got {}", settings.offset_distance));
        return moved_object(base, settings.offset_distance, number_in(value, 0.0, false, "sphere radii in [0, 1e6]"));
    }
    if (axis == "neighbour") {
        if (value == "none") return base;
        return with_neighbour(base, number_in(value, 0.0, true, "\"none\" or a gap in (0, 1e6] sphere radii"));
    }
    return shaped(base, value, settings);
}

}  // namespace

const std::vector<FailureAxis>& failure_axes() {
    static const std::vector<FailureAxis> axes{{"distance", "environment.distance", "infinite", "parallax"},
                                               {"offset", "object.offset_radii", "0", "moved object"},
                                               {"neighbour", "neighbour.gap_radii", "none", "inter-object"},
                                               {"shape", "object.shape", "sphere", "harder shape"}};
    return axes;
}

const FailureAxis* find_failure_axis(const std::string& name) {
    for (const FailureAxis& a : failure_axes())
        if (name == a.name) return &a;
    return nullptr;
}

Scene nearby_environment_placement(Scene s, double radii) {
    const glm::dvec3 o = s.sphere().center, eye = orbited_eye(s.camera);
    const double r = s.sphere().radius, d = glm::length(eye - o), distance = radii * r;
    s.environment.distance = distance;
    s.environment.center = o;
    if (d < distance && r < distance) return s;
    // On the segment towards the eye at u = (d - r) / 2, both lie (d + r) / 2 from the centre.
    if ((d + r) / 2.0 >= distance)
        throw InputError(fmt::format("an environment of {} sphere radii cannot hold both the eye ({} from the "
                                     "sphere's centre) and the sphere",
                                     radii, d));
    s.environment.center = o + (d - r) / 2.0 * (eye - o) / d;
    return s;
}

Scene failure_scene(const Scene& base, const std::string& axis, const nlohmann::json& value, const FailureAxisSettings& settings) {
    if (!find_failure_axis(axis)) throw InputError(fmt::format("no built-in axis named \"{}\" (distance, offset, neighbour, shape)", axis));
    try {
        Scene s = varied(base, axis, value, settings);
        validate_scene(s);
        return s;
    } catch (const InputError& e) {
        throw InputError(fmt::format("{} axis, value {}: {}", axis, value.dump(), e.what()));
    }
}

nlohmann::json failure_axis_label(const std::string& axis, const nlohmann::json& value) {
    if (axis != "shape" || value == "sphere") return value;
    const nlohmann::json* file = value.is_object() && value.contains("file") ? &value["file"] : &value;
    return file->is_string() ? nlohmann::json(fs::path(file->get<std::string>()).stem().string()) : value;
}

}  // namespace glassbench
