// Seed section 2.3: one vertex shader for every sphere program; it passes the world-space position
// and normal to the fragment shader as varyings. The analytic silhouette draws its bounding proxy
// through the same shader (its normal is unused).
uniform mat4 u_view_projection;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_position;
out vec3 v_normal;

void main() {
    v_position = a_position;
    v_normal = a_normal;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
