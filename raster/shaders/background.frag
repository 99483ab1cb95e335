// Seed section 2.2: the background looks the environment up with the recovered world direction.
// Alpha (coverage and flags, sphere_main.glsl) is 0: no sphere here.
//
// GB_EXACT_BACKGROUND (GL 4.5 only: raster.background "exact") recomputes the direction per
// fragment in double precision exactly as the reference's camera does (Camera::ray, scene/camera.cpp:
// the same operations in the same order, then rounded to float), so with matched footprints both
// renderers hand the cube map the same float direction and their backgrounds differ only by the
// samplers' texel arithmetic. The seed's quad interpolates M_tex * corner across the screen in float,
// a few ulps off that direction.
uniform samplerCube u_env;
uniform mat3 u_world_to_env;
in vec3 v_direction;
layout(location = 0) out vec4 o_colour;

#ifdef GB_EXACT_BACKGROUND
uniform dvec3 u_forward;        // Camera::forward()
uniform dvec3 u_right;          // Camera::right()
uniform dvec3 u_up;             // Camera::up()
uniform double u_tan_half_fov;  // tan(vfov / 2)
uniform ivec2 u_image_size;     // the image's width and height, pixels
uniform int u_ssaa;             // sub-pixels per pixel side: the target is u_ssaa x the image

vec3 world_direction() {
    // The fragment's sub-pixel (a, b) of image pixel (px, py), rows counted from the top as the
    // camera counts them (gl_FragCoord counts the target's rows from the bottom).
    const int n = u_ssaa;
    const int column = int(gl_FragCoord.x), row = u_image_size.y * n - 1 - int(gl_FragCoord.y);
    const double x = double(column / n) + (double(column % n) + 0.5) / double(n);
    const double y = double(row / n) + (double(row % n) + 0.5) / double(n);
    const double aspect = double(u_image_size.x) / double(u_image_size.y);
    const double ndc_x = 2.0 * x / double(u_image_size.x) - 1.0;
    const double ndc_y = 1.0 - 2.0 * y / double(u_image_size.y);
    const dvec3 d = u_forward + (ndc_x * u_tan_half_fov * aspect) * u_right + (ndc_y * u_tan_half_fov) * u_up;
    return vec3(normalize(d));
}
#else
vec3 world_direction() { return v_direction; }
#endif

void main() {
    o_colour = vec4(texture(u_env, u_world_to_env * world_direction()).rgb, 0.0);
}
