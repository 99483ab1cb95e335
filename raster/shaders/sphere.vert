// Seed section 2.3: one vertex shader for every sphere program. Each triangle's provoking vertex
// carries the triangle's three corners and their normals (corner_mesh()); the part of the
// fragment's ray-triangle test that depends only on the triangle and the eye is computed here and
// passed on flat, so each fragment only intersects its own pixel's ray with the triangle
// (surface.glsl). The analytic silhouette draws its bounding proxy through the same shader (the
// flat values are unused).
uniform mat4 u_view_projection;
uniform mat4 u_fragcoord_to_ray;
uniform vec3 u_eye;
// A translation added to every position: 0 in the raster (GL's default value, so its frame is
// unchanged); the live page's offset slider moves object 0 with it between its reference points.
uniform vec3 u_translate;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_p0;
layout(location = 2) in vec3 a_p1;
layout(location = 3) in vec3 a_p2;
layout(location = 4) in vec3 a_n0;
layout(location = 5) in vec3 a_n1;
layout(location = 6) in vec3 a_n2;
#ifdef GB_TWO_SIDED
layout(location = 7) in vec3 a_thickness;  // the corners' d_N (method two-sided)
flat out vec3 v_thickness;
#endif
// Moller and Trumbore, "Fast, minimum storage ray/triangle intersection" (1997), for the ray
// eye + t d: with e1 = p1 - p0, e2 = p2 - p0, s = eye - p0 and q = s x e1, their determinant and
// numerators are scalar triple products, rewritten so that d appears once:
// det = e1 . (d x e2) = d . (e2 x e1), b1 det = s . (d x e2) = d . (e2 x s), b2 det = d . q,
// t det = e2 . q. The fragment's d is R f, f = (gl_FragCoord.xy, 1) and R the first three rows of
// u_fragcoord_to_ray with its last two columns summed (window z = w = 1), so each d . v is
// f . (R^T v), and t d = (t det) R f / det. R is every triangle's, so only t det is passed on and
// the fragment forms (t det) R as this stage would. The 19 floats are packed into five four-float
// slots (seven unpacked): llvmpipe's cost per triangle grows with them (docs/raster.md, Geometry).
flat out vec4 v_det_axis;  // xyz: R^T (e2 x e1); w: t det = e2 . q
flat out vec4 v_b1_axis;   // xyz: R^T (e2 x s); w: n2.x
flat out vec4 v_b2_axis;   // xyz: R^T q; w: n2.y
flat out vec4 v_n0;        // xyz: n0; w: n2.z
flat out vec3 v_n1;

void main() {
    mat4 m = u_fragcoord_to_ray;
    mat3 to_ray = mat3(m[0].xyz, m[1].xyz, m[2].xyz + m[3].xyz);
    mat3 to_ray_t = transpose(to_ray);
    vec3 p0 = a_p0 + u_translate;
    vec3 e1 = a_p1 - a_p0;
    vec3 e2 = a_p2 - a_p0;
    vec3 s = u_eye - p0;
    vec3 q = cross(s, e1);
    v_det_axis = vec4(to_ray_t * cross(e2, e1), dot(e2, q));
    v_b1_axis = vec4(to_ray_t * cross(e2, s), a_n2.x);
    v_b2_axis = vec4(to_ray_t * q, a_n2.y);
    v_n0 = vec4(a_n0, a_n2.z);
    v_n1 = a_n1;
#ifdef GB_TWO_SIDED
    v_thickness = a_thickness;
#endif
    gl_Position = u_view_projection * vec4(a_position + u_translate, 1.0);
}
