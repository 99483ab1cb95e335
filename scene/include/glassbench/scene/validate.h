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
inline constexpr IntRange kFaceSizeRange{0, 4096};     // environment.face_size, texels; 0 = automatic
inline constexpr IntRange kSppRange{1, 1 << 16};       // reference.spp, a perfect square
inline constexpr IntRange kDepthRange{1, 1 << 16};     // reference.max_depth, interfaces
inline constexpr IntRange kSeedRange{0, 1LL << 53};    // reference.seed (exact in a JSON double)
inline constexpr IntRange kMsaaRange{1, 4};            // raster.msaa: 1, 2 or 4
inline constexpr IntRange kSsaaRange{1, 16};           // raster.ssaa, per side
inline constexpr IntRange kBouncesRange{0, 4096};      // raster.bounces
inline constexpr int kMaxObjects = 64;                 // objects in a scene
inline constexpr double kMaxEnvironmentDistance = 1e12;  // environment.distance, scene units
inline constexpr double kMaxNormalStrength = 16.0;     // material.normal_map.strength, [0, 16]
inline constexpr double kMinWavelengthNm = 300.0;      // material.dispersion.wavelengths_nm
inline constexpr double kMaxWavelengthNm = 2500.0;

// The raster programs (docs/raster.md), in the order charts and tables list them: background (no
// sphere), the seed's normal, reflect, refract, fresnel, dispersion, then fresnel-exact,
// sphere-exact, the field's fix for a nearby environment, parallax, and last the user's own shader.
const std::vector<std::string>& raster_method_names();
// The method that draws with the user's GLSL file, raster.shader (docs/raster.md "Your own shader").
inline constexpr const char* kUserShaderMethod = "shader";
// The method name that stands for the reference itself in sweeps (a point rendered by the
// reference at its own settings, compared with the truth); a scene may name it, the raster not.
inline constexpr const char* kReferenceMethod = "reference";
// Throws InputError "<where>: unknown raster method "m" (valid: ...)" for a name not listed.
void check_raster_method(const std::string& method, const std::string& where);
// The same, and for kUserShaderMethod that `scene` names a file in raster.shader: what every
// consumer that draws `scene` with `method` (the scene's own, or one of a --method list) calls.
void check_raster_method(const std::string& method, const Scene& scene, const std::string& where);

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
