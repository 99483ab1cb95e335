// Seed section 2.2: the background is a quad given directly in clip coordinates at the far plane;
// M_tex = inverse(view rotation) * inverse(projection) turns a clip position back into the world
// direction from the eye through it. Only .xyz is used: for a perspective projection it is the
// eye-space direction (x tan*aspect, y tan, -1) whatever the depth, so no division by w is needed.
uniform mat4 u_tex;
layout(location = 0) in vec4 a_clip;
out vec3 v_direction;

void main() {
    gl_Position = a_clip;
    v_direction = (u_tex * a_clip).xyz;
}
