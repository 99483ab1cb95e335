// --method shader: the program's shade() is the user's function applied to the fragment's Surface,
// built exactly as the built-in methods compute their n and incident, so that a user_shade() with a
// built-in's body compiles to the built-in's arithmetic (tests/raster/user_shader_test.cpp).
vec3 shade(vec3 position, vec3 normal) {
    Surface s;
    s.position = position;
    s.geometric_normal = normal;
    s.normal = shading_normal(normal);
    s.incident = normalize(position - u_eye);
    s.view = -s.incident;
    return user_shade(s);
}
