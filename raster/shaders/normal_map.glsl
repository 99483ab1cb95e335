// Seed section 2.4, shared by every sphere program: the shading normal from the scene's normal map.
// UV and tangent frame exactly as sphere_frame() in scene/include/glassbench/normal_map.h, computed
// per fragment from the geometric normal: u = 0.5 + atan(n.z, n.x)/(2 pi), v = acos(n.y)/pi,
// t = normalize(cross(n, +Y)) (+X at the poles), b = cross(t, n); then
// N = normalize(strength m.x t + strength m.y b + m.z n) with m the tangent-space texel.
#ifdef GB_NORMAL_MAP
uniform sampler2D u_normal_map;
uniform float u_normal_strength;

vec3 shading_normal(vec3 n) {
    const float pi = 3.14159265358979;
    float u = 0.5 + atan(n.z, n.x) / (2.0 * pi);
    float v = acos(clamp(n.y, -1.0, 1.0)) / pi;
    vec3 c = cross(n, vec3(0.0, 1.0, 0.0));
    float len = length(c);
    vec3 t = len > 1e-12 ? c / len : vec3(1.0, 0.0, 0.0);
    vec3 b = cross(t, n);
    vec3 m = texture(u_normal_map, vec2(u, v)).xyz;
    return normalize(u_normal_strength * m.x * t + u_normal_strength * m.y * b + m.z * n);
}
#else
vec3 shading_normal(vec3 n) {
    return n;
}
#endif
