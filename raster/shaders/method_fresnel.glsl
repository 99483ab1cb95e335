// --method fresnel, seed section 2.5.2: reflection and single refraction mixed with the empirical
// coefficient k = clamp(bias + scale pow(1 + dot(I, N), power), 0, 1):
// colour = k cReflected + (1 - k) cRefracted.
uniform float u_eta_ratio;

vec3 shade(vec3 position, vec3 normal) {
    vec3 n = shading_normal(normal);
    vec3 incident = normalize(position - u_eye);
    vec3 c_reflected = env(reflect(incident, n));
    vec3 c_refracted = env(refract_checked(incident, n, u_eta_ratio));
    float k = empirical_fresnel(incident, n);
    return k * c_reflected + (1.0 - k) * c_refracted;
}
