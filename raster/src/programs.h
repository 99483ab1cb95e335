// The raster programs: which shader files make each --method, and the #define switches of a
// scene (normal map, analytic silhouette, guarded TIR, dispersion, polarisation), and the uniforms
// they read. Private to the raster library. Depends on the scene library and GLM.
#pragma once

#include <cstddef>
#include <string>

#include <glm/mat3x3.hpp>

#include "gl_program.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/scene.h"
#include "sphere_geometry.h"

namespace glassbench::raster_detail {

// Which prelude heads every stage: desktop GLSL 4.50 (OSMesa) or GLSL ES 3.00 (WebGL2).
enum class ShaderTarget { gl45, es300 };

// The background pass's stages.
StageSource background_vertex(ShaderTarget target);
// `rays` exact: directions per fragment in double, as the reference's camera (GL 4.5 only: Error
// for ES 3.00, which has no doubles).
StageSource background_fragment(ShaderTarget target, BackgroundRays rays = BackgroundRays::seed);
// The object pass's stages for scene.raster.method (not "background") and the switches of object
// `object` (its material; the analytic silhouette only for a sphere).
// Method two-sided's vertex stage also passes the corners' d_N on (attribute 7, GB_TWO_SIDED).
StageSource sphere_vertex(ShaderTarget target, const std::string& method = "");
// Method two-sided's back-face pass of object `object`: the same vertex stage (without d_N), and a
// fragment stage writing the back face's outward normal and eye distance (back_faces.glsl).
StageSource back_face_fragment(const Scene& scene, ShaderTarget target, std::size_t object);
// For method "shader", `user` is the user's file (Error if null), checked by check_user_shade_defined.
StageSource sphere_fragment(const Scene& scene, ShaderTarget target, std::size_t object = 0,
                            const UserShader* user = nullptr);
// Throws InputError "FILE: defines no function vec3 user_shade(Surface s) ..." unless the text
// (comments aside) defines a function of that name returning vec3.
void check_user_shade_defined(const UserShader& user);

// Texture units the programs sample: the environment cube map, the normal map, method
// dynamic-cube's cube map of the drawn object and method two-sided's back-face texture of it.
constexpr int kEnvUnit = 0;
constexpr int kNormalMapUnit = 1;
constexpr int kDynamicCubeUnit = 2;
constexpr int kBackFaceUnit = 3;

// The camera uniforms of `camera` with the given near and far planes (raster_camera_uniforms, and
// the views from an object's centre that fill its dynamic cube).
CameraUniforms camera_uniforms(const Camera& camera, const DepthPlanes& depth);

// Sets the background program's uniforms for the scene's camera (u_tex = seed section 2.2's
// M_tex, from raster_camera_uniforms) and the environment rotation.
void set_background_uniforms(const GlProgram& program, const CameraUniforms& camera, const glm::mat3& world_to_env);
// The exact background's uniforms: the camera's basis (`frame`: the GL frame's camera, ssaa times
// the image per side) and the image's size and ssaa, so each fragment finds its sub-pixel.
void set_exact_background_uniforms(const GlProgram& program, const Camera& frame, int ssaa);
// Sets the uniforms of a sphere program that depend on the view: u_view_projection,
// u_fragcoord_to_ray and u_eye.
void set_camera_uniforms(const GlProgram& program, const CameraUniforms& camera);
// Sets every uniform an object's program reads, from the scene's camera (`camera`, whose depth range
// spans every object), object `object`'s sphere and material, the raster settings and the
// environment rotation.
void set_sphere_uniforms(const GlProgram& program, const Scene& scene, std::size_t object, const CameraUniforms& camera,
                         const glm::mat3& world_to_env);

}  // namespace glassbench::raster_detail
