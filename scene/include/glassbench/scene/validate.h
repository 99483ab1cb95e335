// The rules of a scene, in one place: every field's limits as named constants, the raster method
// names, and validate_scene, which the parser, both renderers, the experiments, live and the CLI
// (after its overrides) all call. Depends on scene.h.
#pragma once

#include <string>
#include <vector>

#include "glassbench/scene/scene.h"

namespace glassbench {

// Field limits (docs/scene-format.md lists them with the fields).
struct IntRange {
    long long lo;
    long long hi;
};
inline constexpr IntRange kImageSideRange{1, 16384};   // camera.width/height, pixels (OpenGL 4.5's minimum texture limit)
inline constexpr IntRange kSegmentsRange{3, 4096};     // sphere.tessellation.segments
inline constexpr IntRange kRingsRange{2, 4096};        // sphere.tessellation.rings
// environment.face_size, texels; 0 = automatic. 16384 is OpenGL 4.5's least GL_MAX_CUBE_MAP_TEXTURE_SIZE
// (core spec, table 23.53). Two rules below it depend on the run: the cube's bytes against the memory
// budget (Environment::load), and the raster's cube against what its GL driver accepts as RGBA32F
// (RasterRenderer::set_environment; llvmpipe stops at 4092, 1.50 GiB).
inline constexpr IntRange kFaceSizeRange{0, 16384};
inline constexpr IntRange kSppRange{1, 1 << 16};       // reference.spp, a perfect square
inline constexpr IntRange kDepthRange{1, 1 << 16};     // reference.max_depth, interfaces
inline constexpr IntRange kSeedRange{0, 1LL << 53};    // reference.seed (exact in a JSON double)
inline constexpr IntRange kMsaaRange{1, 4};            // raster.msaa: 1, 2 or 4
inline constexpr IntRange kSsaaRange{1, 16};           // raster.ssaa, per side
inline constexpr IntRange kBouncesRange{0, 4096};      // raster.bounces
// raster.dynamic_cube.size, texels per face side: a 2048 cube is 384 MiB as RGBA32F, and the raster
// holds one per object (two from depth 2 on) within its 4 GiB of render targets.
inline constexpr IntRange kDynamicCubeSizeRange{1, 2048};
inline constexpr IntRange kDynamicCubeDepthRange{1, 8};  // raster.dynamic_cube.depth, cube levels
inline constexpr int kMaxObjects = 64;                 // objects in a scene
inline constexpr double kMaxEnvironmentDistance = 1e12;  // environment.distance, scene units
inline constexpr double kMaxNormalStrength = 16.0;     // material.normal_map.strength, [0, 16]
inline constexpr double kMinWavelengthNm = 300.0;      // material.dispersion.wavelengths_nm
inline constexpr double kMaxWavelengthNm = 2500.0;
// reference.spectral: wavelengths per camera sample (0 = the three RGB channels). 64 samples of the
// 400 nm range are 6.25 nm apart, finer than the 5 nm the CIE tabulates its abridged functions at.
inline constexpr IntRange kSpectralRange{0, 64};
// The spectral reference's wavelength range, nm: where the CIE 1931 functions are not negligible
// (CIE 015 integrates colorimetric sums over 380-780 nm; y-bar is 3.9e-5 of its peak at 380 nm and
// 1.5e-5 at 780 nm), so every wavelength traced carries light the eye sees.
inline constexpr double kSpectralRangeNm[2] = {380.0, 780.0};
// Whether the spectral reference can trace `material`: it needs the glass's index at every
// wavelength, a formula that holds (material.glass, dispersion.glass) or one index for all; three
// channel indices alone (dispersion.ior, or a tool's own) describe three wavelengths only.
// validate_scene refuses reference.spectral > 0 on a scene with a material that fails this.
bool spectral_traceable(const MaterialSettings& material);

// Precision limits (docs/scene-format.md, "Precision limits"). The raster draws in float, Embree
// traverses in float and the shaders square and multiply lengths, so a scene is refused where float
// cannot hold or resolve it rather than rendered as a NaN, a crash or a vanished sphere.
// Every coordinate magnitude (the eye, the target, the objects' reach along each axis): the float
// shaders turn NaN near 1e14 and Embree refuses ray origins beyond 1.8e18; 1e9 keeps 1e5 below the first.
inline constexpr double kMaxCoordinate = 1e9;
// Every object's size and the eye's distance to every surface, at least: 1e-9 is the camera's
// smallest eye-target distance, and lengths down to it render alike in both renderers.
inline constexpr double kMinLength = 1e-9;
// The scene's extent E (the largest coordinate magnitude of the eye and the objects) over each
// object's size and over the eye's distance to each surface, at most: float resolves 6e-8 E, so
// 1e4 keeps every size and gap above 1600 float steps; at 1e4 the raster's sphere covers the
// reference's pixels exactly, at 1e5 it already differs (tests/integration/precision_limits_test).
inline constexpr double kMaxExtentRatio = 1e4;
// Every index of refraction (ior, ior_outside, dispersion.ior): ratios up to 1e12 and their
// squares stay finite in every float program; physical indices lie far inside.
inline constexpr double kMinIor = 1e-6;
inline constexpr double kMaxIor = 1e6;
// Triangles the raster draws for the whole scene (the UV spheres' 2 segments (rings - 1) and the
// meshes'): 84 bytes a corner vertex, so 1.4 GB at this cap, a 4096 x 2048 sphere, which llvmpipe
// draws; 4096 x 4094 exhausts it (a crash inside the driver after 7 GB).
inline constexpr long long kMaxSceneTriangles = 2LL * 4096 * 2047;

// The raster programs (docs/raster.md), in the order charts and tables list them: background (no
// sphere), the seed's normal, reflect, refract, fresnel, dispersion, then fresnel-exact,
// sphere-exact, the field's fix for a nearby environment, parallax, its fix for the other objects,
// dynamic-cube, the image-space second refraction, two-sided, and last the user's own shader.
const std::vector<std::string>& raster_method_names();
// The method that draws with the user's GLSL file, raster.shader (docs/raster.md "Your own shader").
inline constexpr const char* kUserShaderMethod = "shader";
// The method that shades each object from its own cube map of the rest of the scene (raster.dynamic_cube).
inline constexpr const char* kDynamicCubeMethod = "dynamic-cube";
// fresnel-exact with its lookups corrected for a finite environment (Bjorke 2004).
inline constexpr const char* kParallaxMethod = "parallax";
// Whether the raster corrects its lookups for the environment's sphere: method parallax always,
// fresnel-exact and sphere-exact with raster.parallax (the methods whose lookups start from the
// point the ray leaves); the seed's programs and the others keep the lookup by direction.
bool parallax_lookup(const RasterSettings& raster);
// The method that refracts twice, the exit found in a back-face pass (Wyman 2005, docs/raster.md).
inline constexpr const char* kTwoSidedMethod = "two-sided";
// The method name that stands for the reference itself in sweeps (a point rendered by the
// reference at its own settings, compared with the truth); a scene may name it, the raster not.
inline constexpr const char* kReferenceMethod = "reference";
// Why `method` cannot draw `scene`, or "" if it can: sphere-exact follows a sphere in closed form
// and draws no mesh. The raster refuses such a scene, the live page lists the method as
// unavailable, and a sweep leaves such points out (its results' "skipped").
std::string method_cannot_draw(const Scene& scene, const std::string& method);
// Throws InputError "<where>: unknown raster method "m" (valid: ...)" for a name not listed.
void check_raster_method(const std::string& method, const std::string& where);
// The same, and for kUserShaderMethod that `scene` names a file in raster.shader: what every
// consumer that draws `scene` with `method` (the scene's own, or one of a --method list) calls.
void check_raster_method(const std::string& method, const Scene& scene, const std::string& where);

// One object's bounds as the precision rules and the raster's depth planes see them: its largest
// coordinate magnitude, its size (a sphere's radius, the radius of the sphere round a mesh's box),
// the eye's distance to its surface (the nearest point of a mesh's triangles, mesh_file.h) and to
// its farthest point. known is false for a mesh whose file is not loaded yet.
struct ObjectBounds {
    bool known = false;
    double reach = 0.0;
    double size = 0.0;
    double eye_gap = 0.0;
    double eye_reach = 0.0;
};

// The raster's depth planes: every surface a camera can see lies between them.
struct DepthPlanes {
    double near_plane = 0.0;  // view depth, > 0
    double far_plane = 0.0;   // view depth, > near_plane
};
// The near plane over the least eye-surface distance g of a camera's objects: kNearFraction cos θ,
// θ the angle between the frustum's axis and its corner rays, tan θ = tan(fov_y / 2) sqrt(1 +
// aspect^2). A visible point at distance >= g from the eye makes an angle <= θ with the axis, so
// its view depth is >= g cos θ: no visible surface is clipped. kNearFraction = 1/2 keeps a margin
// for the float rounding of the vertices (at most 6e-8 E, below g / 1600 under kMaxExtentRatio)
// and of the projection, at the cost of one bit of depth precision.
inline constexpr double kNearFraction = 0.5;
double near_plane_factor(double fov_y_deg, double aspect);
// near = near_plane_factor x the least eye_gap, far = 2 x the largest eye_reach, over `bounds`
// (every object's, seen from the camera's eye; all known). What the raster draws with.
DepthPlanes depth_planes(const std::vector<ObjectBounds>& bounds, double fov_y_deg, double aspect);
// The depth step the raster's depth test must resolve at the farthest surface, as a fraction of
// the smallest object's size, wherever two surfaces can cover one pixel (several objects, or a
// mesh, which may be non-convex; one sphere is convex and culled, so depth decides nothing).
// With window depth w(z) = F (z - n) / ((F - n) z), a depth step eps is a view-depth step
// dz = eps (F - n) z^2 / (F n) < eps z^2 / n. The buffer is GL_DEPTH_COMPONENT32F: below w = 1
// floats are 2^-24 apart, and the projection and gl_FragDepth = 0.5 z_ndc + 0.5 round in float
// once more, so eps = 2^-23 (a 24-bit fixed-point buffer, 2^-24 everywhere, is within it). At the
// farthest surface z_f, with n = near_plane_factor g, dz <= tau s asks g >= eps z_f^2 / (tau s
// near_plane_factor): refused closer, since the renderers could then disagree on which of two
// surfaces tau s apart is in front.
inline constexpr double kDepthEpsilon = 1.0 / (1 << 23);
inline constexpr double kDepthResolution = 1e-3;

// The precision limits over every object (bounds[i] for objects[i]) and the triangle budget over
// the spheres' tessellation plus mesh_triangles. validate_scene calls it with the spheres alone;
// check_scene_geometry again once the meshes are loaded. Throws InputError naming the field.
void check_precision(const Scene& scene, const std::vector<ObjectBounds>& bounds, long long mesh_triangles);

// n for spp = n*n, or 0 if spp is not a perfect square in kSppRange.
int spp_side(long long spp);

// Checks every field against its rule and the rules that join sections (the eye outside the
// sphere, an up vector not along the view, the supersampled frame within kImageSideRange, the eye
// and the sphere inside a finite environment's sphere).
// Throws InputError "<scene.source>: <field>: <rule>, got <value>" for the first that fails.
void validate_scene(const Scene& scene);

// The camera section's rules alone (validate_scene's first), for a camera built without a scene;
// messages start "<source>: camera.<field>: ".
void validate_camera(const CameraSettings& camera, const std::string& source);

}  // namespace glassbench
