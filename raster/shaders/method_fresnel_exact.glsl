// --method fresnel-exact (beyond the seed): the fresnel program with the empirical coefficient
// replaced by the exact unpolarised Fresnel reflectance F at the entry interface:
// colour = F cReflected + (1 - F) cRefracted, still one refraction (the exit is ignored). Each
// channel uses its own index (u_channel_ior). A mirror material reflects everything.
// --method parallax is this program with GB_PARALLAX: both lookups corrected for a nearby
// environment (env_from, sphere_common.glsl). --method dynamic-cube is it with GB_DYNAMIC_CUBE:
// both lookups in the object's own cube map of the other objects.
uniform vec3 u_channel_ior;
uniform float u_ior_outside;
uniform int u_mirror;

float single_refraction(vec3 position, vec3 incident, vec3 n, float ior, int channel, vec3 c_reflected) {
    float f = fresnel_unpolarised(abs(dot(incident, n)), u_ior_outside, ior);
    // F = 1 at total internal reflection: the refracted lookup would get weight 0 (and a zero vector).
    if (f >= 1.0) return c_reflected[channel];
    vec3 t = refract(incident, n, u_ior_outside / ior);
    return f * c_reflected[channel] + (1.0 - f) * env_from(position, t)[channel];
}

vec3 shade(vec3 position, vec3 normal) {
    vec3 n = shading_normal(normal);
    vec3 incident = normalize(position - u_eye);
    vec3 c_reflected = env_from(position, reflect(incident, n));
    if (u_mirror != 0) return c_reflected;
    return vec3(single_refraction(position, incident, n, u_channel_ior.r, 0, c_reflected),
                single_refraction(position, incident, n, u_channel_ior.g, 1, c_reflected),
                single_refraction(position, incident, n, u_channel_ior.b, 2, c_reflected));
}
