// The visible sphere point of a fragment, from the eye ray through the fragment's own pixel (or
// sample) position: gl_FragCoord times u_fragcoord_to_ray (the background's M_tex after the
// window-to-clip mapping, seed section 2.2). Nothing comes from an interpolated varying, because
// rasterisers interpolate varyings from vertices snapped to their own sub-pixel grids: llvmpipe
// and SwiftShader (the live page) gave normals differing by up to ~1e-3, several 8-bit levels
// where the environment has contrast (docs/live.md).
// Mesh geometry: the ray meets the fragment's triangle, and the normal is the corners' normals
// interpolated with that hit's barycentrics and normalised (seed section 2.3; the same as a
// perspective-correct rasteriser's interpolation at the pixel centre); sphere.vert folds
// u_fragcoord_to_ray into the triangle's flat values, so the fragment starts from gl_FragCoord.
// Analytic silhouette (GB_ANALYTIC): the ray is intersected with the exact sphere, fragments that
// miss are discarded and the depth of the true hit is written; in the back-face pass (GB_BACK_FACES)
// the hit is where the ray leaves the sphere. A mesh's back faces take the same ray-triangle test.
uniform mat4 u_fragcoord_to_ray;

#ifdef GB_ANALYTIC
vec3 pixel_ray() {
    return normalize((u_fragcoord_to_ray * vec4(gl_FragCoord.xy, 1.0, 1.0)).xyz);
}

// Nearest hit of the ray o + t d (d unit) with the sphere, in the form that keeps precision when
// the sphere is small or far (Haines et al., Ray Tracing Gems, chapter 7): the discriminant from
// the perpendicular distance and the near root as c/q. Returns t < 0 on a miss.
float hit_sphere(vec3 o, vec3 d) {
    vec3 f = o - u_center;
    float b = dot(f, d);
    vec3 perp = f - b * d;
    float disc = u_radius * u_radius - dot(perp, perp);
    if (disc < 0.0 || b > 0.0) return -1.0;
    float q = -b + sqrt(disc);
    return (dot(f, f) - u_radius * u_radius) / q;
}

#ifdef GB_BACK_FACES
// The back-face pass (method two-sided): the far root, where the eye ray leaves the sphere; -b > 0
// for a sphere in front of the eye, so the sum does not cancel.
void sphere_surface(out vec3 position, out vec3 normal) {
    vec3 d = pixel_ray();
    vec3 f = u_eye - u_center;
    float b = dot(f, d);
    vec3 perp = f - b * d;
    float disc = u_radius * u_radius - dot(perp, perp);
    if (disc < 0.0 || b > 0.0) discard;
    position = u_eye + (-b + sqrt(disc)) * d;
    normal = (position - u_center) / u_radius;
}
#else
void sphere_surface(out vec3 position, out vec3 normal) {
    vec3 d = pixel_ray();
    float t = hit_sphere(u_eye, d);
    if (t < 0.0) discard;
    position = u_eye + t * d;
    normal = (position - u_center) / u_radius;
    vec4 clip = u_view_projection * vec4(position, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
#ifdef GB_TWO_SIDED
    g_normal_thickness = 2.0 * u_radius;  // the chord along the normal is the diameter
#endif
}
#endif
#else
// Moller and Trumbore (1997) with the triangle's part precomputed in sphere.vert: the barycentrics
// (b1, b2) of the ray's hit with the triangle's plane, and the hit, straight from the fragment's
// window position f (its ray direction is linear in f).
flat in vec4 v_det_axis;  // w: t det
flat in vec4 v_b1_axis;   // w: n2.x
flat in vec4 v_b2_axis;   // w: n2.y
flat in vec4 v_n0;        // w: n2.z
flat in vec3 v_n1;
#ifdef GB_TWO_SIDED
flat in vec3 v_thickness;  // d_N at the triangle's three corners (method two-sided)
#endif

void sphere_surface(out vec3 position, out vec3 normal) {
    vec3 f = vec3(gl_FragCoord.xy, 1.0);
    mat4 m = u_fragcoord_to_ray;
    mat3 hit = v_det_axis.w * mat3(m[0].xyz, m[1].xyz, m[2].xyz + m[3].xyz);  // (t det) R
    float inv_det = 1.0 / dot(f, v_det_axis.xyz);
    float b1 = dot(f, v_b1_axis.xyz) * inv_det;
    float b2 = dot(f, v_b2_axis.xyz) * inv_det;
    position = u_eye + (hit * f) * inv_det;
    vec3 n2 = vec3(v_b1_axis.w, v_b2_axis.w, v_n0.w);
    normal = normalize((1.0 - b1 - b2) * v_n0.xyz + b1 * v_n1 + b2 * n2);
#ifdef GB_TWO_SIDED
    g_normal_thickness = dot(vec3(1.0 - b1 - b2, b1, b2), v_thickness);
#endif
}
#endif
