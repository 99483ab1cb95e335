// --method reflect, seed section 2.3: chrome. incident = position - eye, not normalised (reflect()
// only needs a unit normal); the reflected vector is not normalised either (a cube lookup only
// uses the direction).
vec3 shade(vec3 position, vec3 normal) {
    vec3 n = shading_normal(normal);
    vec3 incident = position - u_eye;
    return env(reflect(incident, n));
}
