// The user's own shader (method "shader", docs/raster.md "Your own shader"): the docs' example, the
// seed's fresnel written as user_shade(), renders bit for bit like the built-in program; it builds
// for GL 4.5 and GLSL ES 3.00 alike; and a bad shader gets errors in the user's own line numbers.
// Uses the raster library's private headers.
#include <gtest/gtest.h>

#include <cstring>

#include "gl_context.h"
#include "gl_program.h"
#include "glassbench/core/error.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/user_shader.h"
#include "programs.h"
#include "raster_test_support.h"

namespace glassbench::raster_detail {
namespace {

UserShader example_shader() { return read_user_shader(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/shaders/fresnel.glsl"); }

Scene user_scene(int size) {
    Scene s = test::small_scene(size, kUserShaderMethod);
    s.raster.shader = "fresnel.glsl";  // the file itself comes in the assets
    return s;
}

// The InputErrors a shader's build throws, or none.
std::vector<std::string> build_errors(const Scene& scene, const UserShader& user, ShaderTarget target) {
    GlContext context;
    try {
        GlProgram("shader", sphere_vertex(target), sphere_fragment(scene, target, 0, &user));
    } catch (const InputErrors& e) {
        return e.lines();
    }
    return {};
}

// Every switch that changes the fresnel program's inputs: the mesh's interpolated normal or the
// analytic one, a normal map, MSAA (several samples per pixel), the guarded refraction.
TEST(UserShader, TheFresnelExampleIsBitwiseTheBuiltIn) {
    const UserShader user = example_shader();
    for (int variant = 0; variant < 8; ++variant) {
        Scene builtin = test::small_scene(40, "fresnel");
        if (variant & 1) builtin.raster.geometry = GeometryMode::analytic;
        if (variant & 2) builtin.raster.msaa = 4;
        if (variant & 4) builtin.raster.guard_tir = true;
        builtin.material().ior = 0.7;  // a bubble: refract() meets total internal reflection, so the flags are exercised
        Scene mine = builtin;
        mine.raster.method = kUserShaderMethod;
        mine.raster.shader = "fresnel.glsl";
        const Environment env = Environment::load(builtin);
        const Image a = render_raster(builtin, env);
        const Image b = render_raster(mine, RenderAssets(env, nullptr, nullptr, &user));
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        // Bitwise, colour and every flag channel: the same arithmetic must give the same bits.
        EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0) << "variant " << variant;
        EXPECT_GT(raster_stats(a).tir_pixels, 0u) << "the bubble must reach total internal reflection";
    }
}

TEST(UserShader, TheFresnelExampleIsBitwiseTheBuiltInWithANormalMap) {
    const UserShader user = example_shader();
    Scene builtin = test::small_scene(40, "fresnel");
    builtin.material().normal_map.builtin = "waves";
    Scene mine = builtin;
    mine.raster.method = kUserShaderMethod;
    mine.raster.shader = "fresnel.glsl";
    const Environment env = Environment::load(builtin);
    const NormalMap map = *load_normal_map(builtin);
    const Image a = render_raster(builtin, RenderAssets(env, &map));
    const Image b = render_raster(mine, RenderAssets(env, &map, nullptr, &user));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
}

TEST(UserShader, BuildsForGl45AndGlslEs300) {
    const UserShader user = example_shader();
    for (ShaderTarget target : {ShaderTarget::gl45, ShaderTarget::es300})
        EXPECT_EQ(build_errors(user_scene(8), user, target), std::vector<std::string>{});
    const ShaderProgramSource es = raster_program_source_es300(user_scene(8), &user);
    EXPECT_EQ(es.fragment.rfind("#version 300 es", 0), 0u);
    EXPECT_NE(es.fragment.find(user.text), std::string::npos);
}

// Line 3 and line 5 of the user's file are wrong; both targets name those lines and no others
// (Mesa follows each mistake with the errors it causes on the same line: one line each).
TEST(UserShader, CompileErrorsGiveOneLinePerErrorWithTheUsersLineNumbers) {
    const UserShader user{"mine.glsl", "// two mistakes\nvec3 user_shade(Surface s) {\n    vec3 c = env(s.nromal);\n"
                                       "    float k = 0.5;\n    return c * undeclared_k;\n}\n"};
    for (ShaderTarget target : {ShaderTarget::gl45, ShaderTarget::es300}) {
        const std::vector<std::string> lines = build_errors(user_scene(8), user, target);
        bool line3 = false, line5 = false;
        for (const auto& l : lines) {
            line3 |= l.rfind("mine.glsl:3: ", 0) == 0;
            line5 |= l.rfind("mine.glsl:5: ", 0) == 0;
            EXPECT_TRUE(l.rfind("mine.glsl:3: ", 0) == 0 || l.rfind("mine.glsl:5: ", 0) == 0) << l;
            EXPECT_EQ(l.find('\n'), std::string::npos);
        }
        EXPECT_TRUE(line3 && line5);
        EXPECT_NE(lines.front().find("nromal"), std::string::npos) << lines.front();
    }
}

TEST(UserShader, ASyntaxErrorOnTheLastLineWithoutANewlineIsNamed) {
    const UserShader user{"mine.glsl", "vec3 user_shade(Surface s) {\n    return s.normal\n}"};
    const std::vector<std::string> lines = build_errors(user_scene(8), user, ShaderTarget::gl45);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].rfind("mine.glsl:3: ", 0), 0u) << lines[0];
}

TEST(UserShader, AWrongSignatureDoesNotFitTheInterface) {
    const UserShader user{"mine.glsl", "vec3 user_shade(vec3 n) {\n    return n;\n}\n"};
    const std::vector<std::string> lines = build_errors(user_scene(8), user, ShaderTarget::gl45);
    ASSERT_FALSE(lines.empty());
    EXPECT_NE(lines[0].find("mine.glsl: does not fit the interface vec3 user_shade(Surface s)"), std::string::npos) << lines[0];
}

TEST(UserShader, AMissingFunctionIsNamedBeforeTheCompiler) {
    for (const char* text : {"vec3 other(Surface s) { return s.normal; }\n",
                             "// vec3 user_shade(Surface s) { return s.normal; }\n",
                             "/* vec3 user_shade(Surface s) { return s.normal; } */\n",
                             "vec3 user_shade(Surface s);\n",  // a prototype defines nothing
                             "vec3 my_user_shade(Surface s) { return s.normal; }\n"}) {
        const UserShader user{"mine.glsl", text};
        try {
            sphere_fragment(user_scene(8), ShaderTarget::gl45, 0, &user);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("mine.glsl: defines no function vec3 user_shade(Surface s)"), std::string::npos)
                << e.what();
        }
    }
    const UserShader spaced{"mine.glsl", "vec3\n  user_shade ( Surface s )\n{ return s.normal; }\n"};
    EXPECT_NO_THROW(sphere_fragment(user_scene(8), ShaderTarget::gl45, 0, &spaced));
}

}  // namespace
}  // namespace glassbench::raster_detail
