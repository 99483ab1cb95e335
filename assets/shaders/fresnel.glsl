// The seed's --method fresnel (section 2.5.2) written as a user shader (docs/raster.md, "Your own
// shader"): reflection and single refraction mixed with the empirical coefficient
// k = clamp(bias + scale pow(1 + dot(I, N), power), 0, 1). It renders bit for bit like the
// built-in program (tests/raster/user_shader_test.cpp).
vec3 user_shade(Surface s) {
    vec3 c_reflected = env(reflect(s.incident, s.normal));
    vec3 c_refracted = env(refract_checked(s.incident, s.normal, u_eta_ratio));
    float k = empirical_fresnel(s.incident, s.normal);
    return k * c_reflected + (1.0 - k) * c_refracted;
}
