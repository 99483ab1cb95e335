// The visible sphere point of a fragment. Mesh geometry: the interpolated world position and the
// normalised interpolated normal (seed section 2.3). Analytic silhouette (GB_ANALYTIC): the eye ray
// through the proxy fragment is intersected with the exact sphere, fragments that miss are
// discarded and the depth of the true hit is written.
in vec3 v_position;
in vec3 v_normal;

#ifdef GB_ANALYTIC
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

void sphere_surface(out vec3 position, out vec3 normal) {
    vec3 d = normalize(v_position - u_eye);
    float t = hit_sphere(u_eye, d);
    if (t < 0.0) discard;
    position = u_eye + t * d;
    normal = (position - u_center) / u_radius;
    vec4 clip = u_view_projection * vec4(position, 1.0);
    gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
}
#else
void sphere_surface(out vec3 position, out vec3 normal) {
    position = v_position;
    normal = normalize(v_normal);
}
#endif
