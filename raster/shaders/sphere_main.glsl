// Every sphere program's entry point: find the surface point, shade it with the program's shade()
// and write colour with coverage 1 in alpha (MSAA resolves it to the covered fraction), plus flags.
layout(location = 0) out vec4 o_colour;
layout(location = 1) out vec4 o_flags;

void main() {
    vec3 position;
    vec3 normal;
    sphere_surface(position, normal);
    o_colour = vec4(shade(position, normal), 1.0);
    o_flags = g_flags;
}
