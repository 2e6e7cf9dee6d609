// The GL state our renderers leave behind (Qt shares the context with its own painting): a
// StateGuard restores every piece it lists, and a whole frame (ray cast on both paths, at reduced
// resolution and in tiles, the selection outline, the overlay shapes) changes nothing the host set,
// on every texture unit the ray caster binds (all of units.glsl's, checked) and beyond.
// The state is captured here by plain queries, independently of StateGuard's own list.
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "core/phantom/Phantom.hpp"
#include "render/GlObjects.hpp"
#include "render/SelectionOutline.hpp"
#include "render/ShapeRenderer.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

// VES_UNIT_COUNT: the texture units of the ray-cast program.
#include "../../shaders/lib/units.glsl"

using namespace ves;

namespace {

// Texture units whose bindings are captured: more than StateGuard restores and the ray caster uses.
constexpr int kCapturedUnits = 16;
static_assert(kCapturedUnits > gl::kGuardedTextureUnits && kCapturedUnits > VES_UNIT_COUNT);

// The capabilities a host may have switched on.
constexpr GLenum kCapabilities[] = {GL_BLEND, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST};

constexpr GLenum kTargets[][2] = {{GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D},
                                  {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D},
                                  {GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY},
                                  {GL_TEXTURE_BUFFER, GL_TEXTURE_BINDING_BUFFER}};

// Every value we check, as integers in a fixed order, with a name for the message.
std::vector<std::pair<std::string, GLint>> capture()
{
    std::vector<std::pair<std::string, GLint>> s;
    const auto integer = [&s](const char* name, GLenum query, int count = 1) {
        GLint v[4]{};
        glGetIntegerv(query, v);
        for (int i = 0; i < count; ++i)
            s.emplace_back(std::string(name) + (count > 1 ? "[" + std::to_string(i) + "]" : ""), v[i]);
    };
    const auto enabled = [&s](const char* name, GLenum cap) { s.emplace_back(name, glIsEnabled(cap)); };
    GLint active = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (int unit = 0; unit < kCapturedUnits; ++unit) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        for (const auto& [target, query] : kTargets) {
            GLint name = 0;
            glGetIntegerv(query, &name);
            s.emplace_back("unit " + std::to_string(unit) + " target " + std::to_string(target), name);
        }
    }
    glActiveTexture(static_cast<GLenum>(active));
    s.emplace_back("active texture", active);
    integer("draw framebuffer", GL_DRAW_FRAMEBUFFER_BINDING);
    integer("read framebuffer", GL_READ_FRAMEBUFFER_BINDING);
    integer("program", GL_CURRENT_PROGRAM);
    integer("vertex array", GL_VERTEX_ARRAY_BINDING);
    integer("array buffer", GL_ARRAY_BUFFER_BINDING);
    integer("viewport", GL_VIEWPORT, 4);
    integer("scissor box", GL_SCISSOR_BOX, 4);
    integer("blend src rgb", GL_BLEND_SRC_RGB);
    integer("blend dst rgb", GL_BLEND_DST_RGB);
    integer("blend src alpha", GL_BLEND_SRC_ALPHA);
    integer("blend dst alpha", GL_BLEND_DST_ALPHA);
    integer("blend equation rgb", GL_BLEND_EQUATION_RGB);
    integer("blend equation alpha", GL_BLEND_EQUATION_ALPHA);
    GLboolean mask[4]{};
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    for (int i = 0; i < 4; ++i)
        s.emplace_back("colour mask[" + std::to_string(i) + "]", mask[i]);
    GLboolean depthMask = GL_FALSE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
    s.emplace_back("depth mask", depthMask);
    integer("cull face mode", GL_CULL_FACE_MODE);
    integer("front face", GL_FRONT_FACE);
    integer("unpack alignment", GL_UNPACK_ALIGNMENT);
    integer("pack alignment", GL_PACK_ALIGNMENT);
    enabled("blend", GL_BLEND);
    enabled("depth test", GL_DEPTH_TEST);
    enabled("cull face", GL_CULL_FACE);
    enabled("scissor test", GL_SCISSOR_TEST);
    enabled("stencil test", GL_STENCIL_TEST);
    return s;
}

void expectSameState(const std::vector<std::pair<std::string, GLint>>& before, const char* what)
{
    const auto after = capture();
    ASSERT_EQ(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i)
        EXPECT_EQ(after[i].second, before[i].second) << what << ": " << before[i].first;
}

// A host's state, every piece away from GL's defaults; the objects live as long as the struct.
struct HostState {
    gl::Texture textures[kCapturedUnits][4];
    gl::Buffer textureBuffer = gl::createBuffer(), arrayBuffer = gl::createBuffer();
    GLuint vertexArray = 0, program = 0;
    OffscreenTarget drawTarget{8, 8}, readTarget{8, 8};

    HostState()
    {
        glNamedBufferData(textureBuffer.id(), 64, nullptr, GL_STATIC_DRAW);
        for (int unit = 0; unit < kCapturedUnits; ++unit)
            for (int t = 0; t < 4; ++t) {
                textures[unit][t] = gl::createTexture(kTargets[t][0]);
                if (kTargets[t][0] == GL_TEXTURE_BUFFER)
                    glTextureBuffer(textures[unit][t].id(), GL_R32F, textureBuffer.id());
                glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
                glBindTexture(kTargets[t][0], textures[unit][t].id());
            }
        glActiveTexture(GL_TEXTURE5);
        glCreateVertexArrays(1, &vertexArray);
        glBindVertexArray(vertexArray);
        glBindBuffer(GL_ARRAY_BUFFER, arrayBuffer.id());
        program = linkedProgram();
        glUseProgram(program);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawTarget.target().framebuffer);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, readTarget.target().framebuffer);
        glViewport(3, 4, 50, 60);
        glScissor(1, 2, 30, 40);
        glBlendFuncSeparate(GL_SRC_COLOR, GL_DST_COLOR, GL_ONE, GL_ZERO);
        glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        glDepthMask(GL_FALSE);
        glCullFace(GL_FRONT_AND_BACK);
        glFrontFace(GL_CW);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
        glPixelStorei(GL_PACK_ALIGNMENT, 8);
        for (const GLenum cap : kCapabilities)
            glEnable(cap);
    }
    ~HostState()
    {
        glUseProgram(0);
        glDeleteProgram(program);
        glBindVertexArray(0);
        glDeleteVertexArrays(1, &vertexArray);
    }

    static GLuint linkedProgram()
    {
        const auto stage = [](GLenum type, const char* source) {
            const GLuint s = glCreateShader(type);
            glShaderSource(s, 1, &source, nullptr);
            glCompileShader(s);
            return s;
        };
        const GLuint vs = stage(GL_VERTEX_SHADER, "#version 450 core\nvoid main() { gl_Position = vec4(0); }\n");
        const GLuint fs = stage(GL_FRAGMENT_SHADER, "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n");
        const GLuint p = glCreateProgram();
        glAttachShader(p, vs);
        glAttachShader(p, fs);
        glLinkProgram(p);
        glDeleteShader(vs);
        glDeleteShader(fs);
        GLint linked = GL_FALSE;
        glGetProgramiv(p, GL_LINK_STATUS, &linked);
        EXPECT_EQ(linked, GL_TRUE);
        return p;
    }
};

} // namespace

TEST(StateGuard, RestoresEveryPieceOfStateItChanges)
{
    context();
    HostState host;
    const auto before = capture();
    {
        gl::StateGuard guard;
        // Dirty everything the guard lists.
        for (int unit = 0; unit < gl::kGuardedTextureUnits; ++unit)
            for (const auto& [target, query] : kTargets) {
                glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
                glBindTexture(target, 0);
            }
        glActiveTexture(GL_TEXTURE0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glUseProgram(0);
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glViewport(0, 0, 1, 1);
        glScissor(0, 0, 1, 1);
        glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
        glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        for (const GLenum cap : kCapabilities)
            glDisable(cap);
    }
    expectSameState(before, "after the guard");
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(StateGuard, AFrameWithEveryPassLeavesTheHostsStateAsItWas)
{
    context();
    const PhantomData phantom = generatePhantom(8.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    scene.camera = viewCamera(phantom.ct.grid, StandardView::Anterior);
    scene.lens.enabled = true;
    scene.settings.silhouetteDarkening = 1.0;
    VolumeRenderer renderer;
    renderer.setData(phantom.ct, &phantom.labels);
    OffscreenTarget target(48, 40);
    SelectionOutline outline;
    ShapeRenderer shapes;
    HostState host;
    const auto before = capture();
    std::uint32_t units = 0; // the texture units the frames bound
    for (const RayMarchPath path : {RayMarchPath::Fragment, RayMarchPath::Compute}) {
        RenderOptions whole;
        whole.idMap = true;
        whole.path = path;
        renderer.render(scene, target.target(), whole);
        units |= renderer.lastFrameTextureUnits();
        expectSameState(before, path == RayMarchPath::Compute ? "compute frame" : "fragment frame");
        RenderOptions tile = whole;
        tile.tilePx = {0, 8, 48, 16};
        renderer.render(scene, target.target(), tile);
        expectSameState(before, "a tile");
        RenderOptions reduced = whole;
        reduced.resolutionScale = 0.5;
        renderer.render(scene, target.target(), reduced);
        expectSameState(before, "a reduced frame");
    }
    scene.settings.smoothBoundaries = false; // the nearest labels' unit instead of the label shares'
    renderer.render(scene, target.target());
    units |= renderer.lastFrameTextureUnits();
    expectSameState(before, "a frame with voxel boundaries");
    EXPECT_EQ(units, (1u << VES_UNIT_COUNT) - 1) << "the frames did not bind every unit of units.glsl";
    for (const int unit : {VES_UNIT_BLOCK_IMPORTANCE, VES_UNIT_LABEL_SHARE, VES_UNIT_TF_SEGMENTS})
        EXPECT_TRUE(units & (1u << unit)) << "unit " << unit;
    const IdMap map = renderer.readIdMap();
    expectSameState(before, "reading the ID map");
    outline.draw(map, 1, target.target());
    expectSameState(before, "the selection outline");
    shapes.draw({Capsule{{10.0f, 10.0f}, {30.0f, 20.0f}, 2.0f, {1, 1, 1, 1}}}, target.target());
    expectSameState(before, "overlay shapes");
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}
