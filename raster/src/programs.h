// The raster programs: which shader files make each --method, and the #define switches of a
// scene (normal map, analytic silhouette, guarded TIR, dispersion, polarisation). Private to the
// raster library. Depends on the scene library.
#pragma once

#include <string>

#include "gl_program.h"
#include "glassbench/scene.h"

namespace glassbench::raster_detail {

// Which prelude heads every stage: desktop GLSL 4.50 (OSMesa) or GLSL ES 3.00 (WebGL2).
enum class ShaderTarget { gl45, es300 };

// The background pass's stages.
StageSource background_vertex(ShaderTarget target);
StageSource background_fragment(ShaderTarget target);
// The sphere pass's stages for scene.raster.method (not "background") and the scene's switches.
StageSource sphere_vertex(ShaderTarget target);
StageSource sphere_fragment(const Scene& scene, ShaderTarget target);

}  // namespace glassbench::raster_detail
