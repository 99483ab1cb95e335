#include <algorithm>

#include <GL/gl.h>
#include <GL/glext.h>

#include "gl_context.h"
#include "gl_program.h"
#include "gl_resources.h"
#include "glassbench/raster/raster.h"
#include "render_target.h"

namespace glassbench {

using namespace raster_detail;

std::vector<glm::vec3> gl_cube_lookup(const CubeMap& cube, const std::vector<glm::vec3>& directions, CubeFilter filter) {
    if (directions.empty()) return {};
    GlContext context;
    // One direction per pixel of a width x height target, row by row from GL row 0.
    const int width = static_cast<int>(std::min<std::size_t>(directions.size(), 256));
    const int height = static_cast<int>((directions.size() + width - 1) / width);
    std::vector<float> texels(static_cast<std::size_t>(width) * height * 3, 0.0f);
    for (std::size_t k = 0; k < directions.size(); ++k)
        for (int c = 0; c < 3; ++c) texels[3 * k + c] = directions[k][c];
    const unsigned env = upload_cube_map(cube, 0, 0);
    if (filter == CubeFilter::nearest) {
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    const unsigned dirs = upload_texture_2d(width, height, texels.data(), Filter::nearest, false, 1);
    std::vector<float> colour;
    {
        const GlProgram program("cube probe", StageSource{"prelude_gl45.glsl", "", {"background.vert"}},
                                StageSource{"prelude_gl45.glsl", "", {"cube_probe.frag"}});
        program.set("u_env", 0);
        program.set("u_directions", 1);
        RenderTarget target(width, height, 1);
        unsigned vao = 0, vbo = 0;
        upload_background_quad(vao, vbo);  // covers the whole target
        target.begin();
        program.use();
        glBindVertexArray(vao);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        check_gl("cube probe");
        target.resolve_and_read();
        colour = target.colour();
        glDeleteBuffers(1, &vbo);
        glDeleteVertexArrays(1, &vao);
    }
    glDeleteTextures(1, &env);
    glDeleteTextures(1, &dirs);
    std::vector<glm::vec3> out(directions.size());
    for (std::size_t k = 0; k < directions.size(); ++k) out[k] = {colour[4 * k], colour[4 * k + 1], colour[4 * k + 2]};
    return out;
}

}  // namespace glassbench
