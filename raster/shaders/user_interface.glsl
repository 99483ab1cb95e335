// --method shader: what the user's `vec3 user_shade(Surface s)` sees (docs/raster.md "Your own
// shader"), besides sphere_common.glsl's env(), refract_checked() and empirical_fresnel() and
// fresnel.glsl's exact reflectances. The material uniforms are every built-in method's, under the
// same names, so a built-in's body can be copied as it is.
uniform float u_eta_ratio;    // ior_outside / ior
uniform vec3 u_eta_ratios;    // ior_outside / (ior_R, ior_G, ior_B)
uniform vec3 u_channel_ior;   // the index per channel (ior thrice without dispersion)
uniform float u_ior_outside;
uniform vec3 u_absorption;    // Beer-Lambert coefficients per unit length, per channel
uniform int u_mirror;         // 1 for a mirror material

// The visible surface point of the fragment's pixel, in world space.
struct Surface {
    vec3 position;          // the point on the object
    vec3 normal;            // unit outward shading normal (normal-mapped when the material has a map)
    vec3 geometric_normal;  // unit outward normal of the geometry, before the normal map
    vec3 incident;          // unit direction from the eye to the point (the seed's I)
    vec3 view;              // unit direction from the point to the eye, -incident
};
