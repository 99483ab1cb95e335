// Seed section 2.3: one vertex shader for every sphere program. The mesh is drawn unindexed and
// every vertex carries its triangle's three corners and their normals, passed on flat, so the
// fragment shader interpolates the normal itself at its own pixel's ray (surface.glsl). The
// analytic silhouette draws its bounding proxy through the same shader (the corners are unused).
uniform mat4 u_view_projection;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_p0;
layout(location = 2) in vec3 a_p1;
layout(location = 3) in vec3 a_p2;
layout(location = 4) in vec3 a_n0;
layout(location = 5) in vec3 a_n1;
layout(location = 6) in vec3 a_n2;
flat out vec3 v_p0;
flat out vec3 v_p1;
flat out vec3 v_p2;
flat out vec3 v_n0;
flat out vec3 v_n1;
flat out vec3 v_n2;

void main() {
    v_p0 = a_p0;
    v_p1 = a_p1;
    v_p2 = a_p2;
    v_n0 = a_n0;
    v_n1 = a_n1;
    v_n2 = a_n2;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
