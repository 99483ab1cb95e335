// Raster approximation: the scene's objects and background drawn by OpenGL 4.5 core through OSMesa
// (llvmpipe) with the seed's environment-mapping programs and exact variants (docs/raster.md); each
// object looks the environment up by direction alone, as the seed's programs do.
// GL and OSMesa types stay behind a pimpl. Depends on the scene library (scene, environment,
// normal maps, camera, image).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "glassbench/scene/assets.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/image.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

// Channels of a raster image, in order: linear colour, the objects' covered fraction of the pixel,
// and three per-pixel fractions (of MSAA samples) flagging the methods' failure points:
// undefined = the program did what GLSL leaves undefined (cube lookup with refract()'s zero vector
// at total internal reflection, or pow() of a negative base); tir = refract() met total internal
// reflection (guarded or not); fresnel_clamped = the empirical coefficient was clamped to [0, 1].
const std::vector<std::string>& raster_channels();

// Per-frame counts of the flag channels (pixels with a value > 0).
struct RasterStats {
    std::size_t object_pixels = 0;           // coverage > 0
    std::size_t undefined_pixels = 0;        // undefined > 0, or a colour that is NaN or infinite
    std::size_t tir_pixels = 0;              // tir > 0
    std::size_t fresnel_clamped_pixels = 0;  // fresnel_clamped > 0
};
RasterStats raster_stats(const Image& image);

// GL_VERSION and GL_RENDERER of a fresh OSMesa context, e.g. "4.5 (Core Profile) Mesa 22.3.6,
// llvmpipe (LLVM 15.0.6, 256 bits)": the Mesa release is only known at run time (`glassbench
// version`). Throws BackendError if OSMesa cannot create the context.
std::string opengl_version();

// The camera uniforms the programs read, in float as GL receives them (matrices column-major):
// u_tex (seed section 2.2's M_tex, clip coordinates to the world direction from the eye),
// u_view_projection, u_fragcoord_to_ray (window coordinates, gl_FragCoord, to that direction) and
// u_eye. The raster sets them from this, and the live page receives them rather than recomputing.
struct CameraUniforms {
    glm::mat4 tex{1.0f};
    glm::mat4 view_projection{1.0f};
    glm::mat4 fragcoord_to_ray{1.0f};
    glm::vec3 eye{0.0f};
};
// `meshes` as RenderAssets::meshes: the depth range spans every object (null without mesh objects).
CameraUniforms raster_camera_uniforms(const Scene& scene, const std::vector<TriangleMesh>* meshes = nullptr);

// The triangles the raster draws for objects[object], as GL receives them: interleaved float
// vertices, world position (3) then unit outward normal (3), and indices counter-clockwise seen
// from outside. A mesh object's placed triangles (`meshes` as RenderAssets::meshes), a sphere's
// UV mesh (uv_sphere_mesh) with geometry "mesh", else the analytic silhouette's bounding quad.
// The renderer uploads exactly this; the live page embeds it.
struct RasterMesh {
    std::vector<float> vertices;
    std::vector<unsigned> indices;
    std::vector<float> thickness;  // d_N per vertex for method two-sided (the chord along -N), else empty
};
RasterMesh raster_object_mesh(const Scene& scene, std::size_t object, const std::vector<TriangleMesh>* meshes = nullptr);

// One uniform of an object's program that depends on the scene alone (not on the camera, the
// environment's rotation or the texture units): its name in the shaders and its value as GL takes it.
struct ObjectUniform {
    std::string name;
    std::variant<int, float, glm::vec3> value;
};
// Every such uniform of objects[object]'s program: its sphere, material (indices, Fresnel
// coefficients, absorption, mirror), the environment's sphere and raster.bounces. The renderer
// sets exactly these; the live page receives them rather than deriving them.
std::vector<ObjectUniform> raster_object_uniforms(const Scene& scene, std::size_t object);

// A program's two stages as GLSL ES 3.00 text for WebGL2 (the live page): the same embedded files
// and #define switches the OSMesa renderer compiles, headed by the ES prelude instead of GL 4.5's.
struct ShaderProgramSource {
    std::string vertex;
    std::string fragment;
};
// The background pass for scene.raster.method "background", else the method's sphere program with
// the switches of the scene and of objects[object] (normal map, analytic silhouette, guarded TIR,
// dispersion, polarisation).
// Method "shader" splices in `user_shader` (the scene's raster.shader file; Error if null). Throws
// InputError for an unknown method or a shader without its user_shade().
// `object` picks the object whose material sets the switches.
ShaderProgramSource raster_program_source_es300(const Scene& scene, const UserShader* user_shader = nullptr,
                                                std::size_t object = 0);
// Method two-sided's back-face pass of objects[object] (Wyman 2005): the sphere programs' vertex
// stage without d_N and the fragment stage writing the nearest back face's outward normal and eye
// distance (back_faces.glsl), the pair the raster compiles for GL 4.5.
ShaderProgramSource raster_back_face_source_es300(const Scene& scene, std::size_t object);

// Method dynamic-cube: the program the other objects in a cube's first level are drawn with
// (looking up the environment); from level 2 on they are drawn with dynamic-cube itself.
inline constexpr const char* kDynamicCubeFirstLevelMethod = "fresnel-exact";
// One of the six views of an object's cube map: its camera uniforms (raster.dynamic_cube.size
// texels a side, 90 degrees, from the object's bounding centre; window (x, y) the face's texel (s, t);
// the depth range spanning the other objects) and the other objects it draws, in ascending order:
// those whose bounding spheres reach into its frustum. An object wholly outside gives the face no
// fragment, so leaving it out changes no texel.
struct CubeFaceView {
    CameraUniforms camera;
    std::vector<std::size_t> objects;
};
// Every object's six views in GL's face order +X -X +Y -Y +Z -Z, [object][face]; `meshes` as
// RenderAssets::meshes. The raster draws its cubes with these; the bench's bare program and the live
// page receive them.
std::vector<std::array<CubeFaceView, 6>> raster_cube_faces(const Scene& scene, const std::vector<TriangleMesh>* meshes = nullptr);

class RasterRenderer {
public:
    // Validates the scene (validate_scene) and the assets (check_render_assets), creates the OpenGL
    // context (BackendError if OSMesa cannot), checks the frame against the GL limits (InputError
    // naming the field) and uploads the assets' normal map and environment (set_environment); it
    // reads no file itself. With raster.ssaa = n the frame is drawn at n*W x n*H and box-filtered to
    // W x H, so each pixel averages the n x n sub-pixel centres a "grid" reference samples. Nothing
    // is drawn yet.
    RasterRenderer(const Scene& scene, const RenderAssets& assets);
    ~RasterRenderer();
    RasterRenderer(const RasterRenderer&) = delete;
    RasterRenderer& operator=(const RasterRenderer&) = delete;

    // Uploads the environment's cube map (RGBA32F, GL_LINEAR, no mipmaps, seamless) and rotation,
    // replacing the one drawn so far. Throws InputError (check_raster_face_size's) before building
    // the cube if the driver would refuse its face size.
    void set_environment(const Environment& environment);
    // Draws one frame and reads it back: raster_channels(), rows top-down. The first call also
    // compiles the shaders (llvmpipe compiles at the first draw). Throws BackendError naming the
    // pass on any GL error.
    Image render();
    // The same frame written into `image`, reusing its storage when it already has the frame's
    // size and channels (for repeated frames, as in benchmarks).
    void render_into(Image& image);
    // Changes every object's empirical Fresnel parameters from the next frame on (the fit evaluates many
    // without a new context and shader compile). Throws InputError if power is negative or any
    // value is not finite.
    void set_fresnel_approx(const FresnelApprox& approx);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// Throws InputError naming environment.face_size (or environment.faces) if this GL driver accepts
// no RGBA32F cube map of `face_size` texels: the largest it accepts is asked through
// GL_PROXY_TEXTURE_CUBE_MAP, once per process (llvmpipe: 4092, below its 16384
// GL_MAX_CUBE_MAP_TEXTURE_SIZE, because it also counts the bytes). Lets a command refuse a face
// size before it spends the conversion on it; RasterRenderer checks the same.
void check_raster_face_size(const Scene& scene, int face_size);

// RasterRenderer(scene, assets).render().
Image render_raster(const Scene& scene, const RenderAssets& assets);

// Looks each direction up in `cube` through llvmpipe with the raster's texture set-up (RGBA32F,
// seamless, no mipmaps, no rotation): the GPU side of the CPU sampler's fidelity tests. The
// renderer always filters linearly; nearest exposes which face and texel GL selects.
enum class CubeFilter { linear, nearest };
std::vector<glm::vec3> gl_cube_lookup(const CubeMap& cube, const std::vector<glm::vec3>& directions,
                                      CubeFilter filter = CubeFilter::linear);

}  // namespace glassbench
