// --method normal, seed section 2.1: the sphere textured by looking the environment up with its
// normal (the seed uses the position of the unit sphere at the origin, the same direction).
vec3 shade(vec3 position, vec3 normal) {
    return env(shading_normal(normal));
}
