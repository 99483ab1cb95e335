// --method dispersion, seed section 2.5.3: one refraction per colour channel with
// etaRatios = ior_outside / (ior_R, ior_G, ior_B); each refracted lookup gives its own channel.
// The reflection and the empirical mix are the fresnel program's.
uniform vec3 u_eta_ratios;

vec3 shade(vec3 position, vec3 normal) {
    vec3 n = shading_normal(normal);
    vec3 incident = normalize(position - u_eye);
    vec3 c_reflected = env(reflect(incident, n));
    vec3 c_refracted;
    c_refracted.r = env(refract_checked(incident, n, u_eta_ratios.r)).r;
    c_refracted.g = env(refract_checked(incident, n, u_eta_ratios.g)).g;
    c_refracted.b = env(refract_checked(incident, n, u_eta_ratios.b)).b;
    float k = empirical_fresnel(incident, n);
    return k * c_reflected + (1.0 - k) * c_refracted;
}
