// Seed section 2.3: one vertex shader for every sphere program. Each triangle's provoking vertex
// carries the triangle's three corners and their normals (corner_mesh()); the part of the
// fragment's ray-triangle test that depends only on the triangle and the eye is computed here and
// passed on flat, so each fragment only intersects its own pixel's ray with the triangle
// (surface.glsl). The analytic silhouette draws its bounding proxy through the same shader (the
// flat values are unused).
uniform mat4 u_view_projection;
uniform vec3 u_eye;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_p0;
layout(location = 2) in vec3 a_p1;
layout(location = 3) in vec3 a_p2;
layout(location = 4) in vec3 a_n0;
layout(location = 5) in vec3 a_n1;
layout(location = 6) in vec3 a_n2;
// Moller and Trumbore, "Fast, minimum storage ray/triangle intersection" (1997), for the ray
// eye + t d: with e1 = p1 - p0, e2 = p2 - p0, s = eye - p0 and q = s x e1, their determinant and
// numerators are scalar triple products, rewritten so that d appears once:
// det = e1 . (d x e2) = d . (e2 x e1), b1 det = s . (d x e2) = d . (e2 x s), b2 det = d . q,
// t det = e2 . q.
flat out vec3 v_det_axis;      // e2 x e1
flat out vec3 v_b1_axis;       // e2 x s
flat out vec3 v_b2_axis;       // q = s x e1
flat out float v_t_numerator;  // e2 . q
flat out vec3 v_n0;
flat out vec3 v_n1;
flat out vec3 v_n2;

void main() {
    vec3 e1 = a_p1 - a_p0;
    vec3 e2 = a_p2 - a_p0;
    vec3 s = u_eye - a_p0;
    v_det_axis = cross(e2, e1);
    v_b1_axis = cross(e2, s);
    v_b2_axis = cross(s, e1);
    v_t_numerator = dot(e2, v_b2_axis);
    v_n0 = a_n0;
    v_n1 = a_n1;
    v_n2 = a_n2;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
