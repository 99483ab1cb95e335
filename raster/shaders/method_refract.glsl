// --method refract, seed section 2.5.1: a single refraction with etaRatio = ior_outside / ior
// (seed: 1.0003 / 1.52); the incident vector is normalised because refract() needs it. The second
// refraction, out of the sphere, is ignored.
uniform float u_eta_ratio;

vec3 shade(vec3 position, vec3 normal) {
    vec3 n = shading_normal(normal);
    vec3 incident = normalize(position - u_eye);
    return env(refract_checked(incident, n, u_eta_ratio));
}
