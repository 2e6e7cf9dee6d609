// The typed ray-cast program (render/RayCastProgram.hpp): the uniform table agrees
// with the GLSL of every variant, a misspelt uniform, a sampler on the wrong unit or a condition
// that differs from the GLSL's fails the link with its name, the vertex stage is compiled once,
// and the bindings unbind every texture and image unit they bound.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "GpuTestSupport.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/RayCastProgram.hpp"
#include "render/ShaderProgram.hpp"
#include "render/VolumeRenderer.hpp"

// VES_UNIT_* and VES_IMAGE_*, as the renderer and the GLSL see them.
#include "../../shaders/lib/units.glsl"

namespace ves {
std::string_view shaderResource(std::string_view name); // the embedded shaders (cmake/Embed.cmake)
}

using namespace ves;

namespace {

struct Edit {
    std::string file, from, to; // every occurrence of `from` in `file` becomes `to`
};

// The embedded shaders the volume renderer compiles, written to a folder of their own with the
// edits applied, and VES_SHADER_DIR pointing there while the object lives (then set back to what
// it was: scripts/mutate-shaders.sh runs this binary with its own folder). Each object has a new
// folder: the renderer keeps the files it read from a folder for the life of the process.
class EditedShaders {
public:
    explicit EditedShaders(const std::vector<Edit>& edits)
        : m_dir(std::filesystem::temp_directory_path() /
                ("ves-edited-shaders-" + std::to_string(::getpid()) + "-" + std::to_string(++s_count)))
    {
        if (const char* previous = std::getenv("VES_SHADER_DIR"))
            m_previous = previous;
        for (const char* file : {"proxy.vert", "proxy.frag", "fullscreen.vert", "raycast.frag", "raycast.comp",
                                 "lib/raymarch.glsl", "lib/compositing.glsl", "lib/shading.glsl", "lib/units.glsl"}) {
            std::string text(shaderResource(file));
            EXPECT_FALSE(text.empty()) << file << " is not embedded";
            for (const Edit& e : edits) {
                if (e.file != file)
                    continue;
                std::size_t count = 0;
                for (std::size_t at = text.find(e.from); at != std::string::npos; at = text.find(e.from, at)) {
                    text.replace(at, e.from.size(), e.to);
                    at += e.to.size();
                    ++count;
                }
                EXPECT_GT(count, 0u) << "'" << e.from << "' is not in " << file;
            }
            std::filesystem::create_directories((m_dir / file).parent_path());
            std::ofstream(m_dir / file, std::ios::binary) << text;
        }
        ::setenv("VES_SHADER_DIR", m_dir.c_str(), 1);
    }
    ~EditedShaders()
    {
        if (m_previous)
            ::setenv("VES_SHADER_DIR", m_previous->c_str(), 1);
        else
            ::unsetenv("VES_SHADER_DIR");
        std::error_code ignored;
        std::filesystem::remove_all(m_dir, ignored);
    }
    EditedShaders(const EditedShaders&) = delete;
    EditedShaders& operator=(const EditedShaders&) = delete;

private:
    static inline int s_count = 0;
    std::filesystem::path m_dir;
    std::optional<std::string> m_previous;
};

// The message of the std::runtime_error that linking `variant` with the edited shaders throws,
// empty when it links.
std::string linkError(const std::vector<Edit>& edits, ShaderVariant variant, bool compute = false)
{
    const EditedShaders shaders(edits);
    VolumeRenderer renderer; // compiles its own stages from the edited copy too
    try {
        renderer.program(variant, compute);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}

std::string joined(const std::vector<std::string>& names)
{
    std::string out;
    for (const std::string& n : names)
        out += n + " ";
    return out;
}

constexpr GLenum kTargets[][2] = {{GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D},
                                  {GL_TEXTURE_3D, GL_TEXTURE_BINDING_3D},
                                  {GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BINDING_2D_ARRAY},
                                  {GL_TEXTURE_BUFFER, GL_TEXTURE_BINDING_BUFFER}};

// The texture bound on `unit` for any of the four targets the ray caster uses (0 when none).
GLint boundOn(GLuint unit)
{
    GLint active = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0 + unit);
    GLint found = 0;
    for (const auto& [target, query] : kTargets) {
        GLint name = 0;
        glGetIntegerv(query, &name);
        found = name != 0 ? name : found;
    }
    glActiveTexture(static_cast<GLenum>(active));
    return found;
}

GLint imageOn(GLuint unit)
{
    GLint name = 0;
    glGetIntegeri_v(GL_IMAGE_BINDING_NAME, unit, &name);
    return name;
}

} // namespace

TEST(RayCastProgram, TheUniformTableStatesExactlyWhatEveryVariantReads)
{
    context();
    VolumeRenderer renderer;
    // Linking checks that every uniform the table names for the variant is active and that every
    // active one is in the table; on llvmpipe, which drops unread uniforms, no other one may be
    // active either, so the table's conditions are exactly the GLSL's.
    const std::vector<ShaderVariant> variants = allValidVariants();
    for (std::size_t i = 0; i < variants.size(); ++i) {
        const ShaderVariant& v = variants[i];
        const RayCastProgram& fragment = renderer.program(v);
        EXPECT_TRUE(fragment.activeOutsideCondition().empty())
            << v.name()
            << " reads uniforms its table entries do not name: " << joined(fragment.activeOutsideCondition());
        EXPECT_EQ(fragment.location(RayUniform::Tile), -1) << v.name();
        // The compute path differs only in its main: a sample of its variants.
        if (i % 16 == 0 || i + 1 == variants.size()) {
            const RayCastProgram& compute = renderer.program(v, true);
            EXPECT_TRUE(compute.activeOutsideCondition().empty())
                << v.name() << " (compute): " << joined(compute.activeOutsideCondition());
            EXPECT_GE(compute.location(RayUniform::Tile), 0) << v.name();
        }
    }
    // The locations the bind helpers use are those of the GLSL's names.
    const RayCastProgram& all = renderer.program(variants.back());
    EXPECT_EQ(all.location(RayUniform::Lens), glGetUniformLocation(all.id(), "u_lens"));
    EXPECT_EQ(all.location(RayUniform::ToneCoolFactor), glGetUniformLocation(all.id(), "u_tone.coolFactor"));
}

TEST(RayCastProgram, AMisspeltUniformSamplerOrConditionFailsTheLinkNamingIt)
{
    context();
    // The unedited copy links: the edits below are what fails.
    EXPECT_EQ(linkError({}, ShaderVariant{kSegmented | kEmptySpaceSkipping}), "");
    // The GLSL reads u_stepMM where the table says u_stepMm: a misspelling on either side looks
    // like this to the check, which names both names and the variant.
    const std::string misspelt = linkError({{"lib/raymarch.glsl", "u_stepMm", "u_stepMM"}}, ShaderVariant{});
    EXPECT_NE(misspelt.find("ray-cast program PLAIN"), std::string::npos) << misspelt;
    EXPECT_NE(misspelt.find("uniform u_stepMm is not an active uniform"), std::string::npos) << misspelt;
    EXPECT_NE(misspelt.find("active uniform u_stepMM is not in the renderer's table"), std::string::npos) << misspelt;
    const std::string compute =
        linkError({{"raycast.comp", "u_tile", "u_tiles"}}, ShaderVariant{kSegmented | kIdOutput}, true);
    EXPECT_NE(compute.find("(compute path)"), std::string::npos) << compute;
    EXPECT_NE(compute.find("u_tile is not an active uniform"), std::string::npos) << compute;
    // A sampler on another unit than the renderer binds its texture to.
    const std::string unit =
        linkError({{"lib/raymarch.glsl", "binding = VES_UNIT_OCCUPANCY", "binding = VES_UNIT_LABELS"}},
                  ShaderVariant{kSegmented | kSmoothBoundaries | kEmptySpaceSkipping});
    EXPECT_NE(unit.find("u_occupancy is bound to unit 4 in the GLSL, to unit 6 in the renderer"), std::string::npos)
        << unit;
    // The lens that no longer reads its uniform: the table's condition is broader than the GLSL's.
    const std::string condition =
        linkError({{"lib/raymarch.glsl", "float d = length(fragCoord - u_lens.xy);", "float d = length(fragCoord);"},
                   {"lib/raymarch.glsl", "max(u_lens.w, 1.0)", "1.0"},
                   {"lib/raymarch.glsl", "smoothstep(u_lens.z - 0.5 * soft, u_lens.z + 0.5 * soft, d)",
                    "smoothstep(9.0 - 0.5 * soft, 9.0 + 0.5 * soft, d)"}},
                  ShaderVariant{kImportance | kMeasureIntensity | kLens});
    EXPECT_NE(condition.find("u_lens is not an active uniform"), std::string::npos) << condition;
    // Fewer clip planes in the GLSL than the cuts can produce (core/model/Cuts.hpp).
    const std::string planes =
        linkError({{"lib/raymarch.glsl", "uniform vec4 u_clipPlanes[9];", "uniform vec4 u_clipPlanes[8];"}},
                  ShaderVariant{kSegmented});
    EXPECT_NE(planes.find("u_clipPlanes holds 8 planes in the GLSL, the cuts need 9"), std::string::npos) << planes;
}

TEST(RayCastProgram, TheVertexStageIsCompiledOncePerRendererNotPerVariant)
{
    context();
    const std::size_t vertexBefore = shaderCompileCount("fullscreen.vert");
    VolumeRenderer renderer;
    EXPECT_EQ(shaderCompileCount("fullscreen.vert"), vertexBefore + 1);
    const std::size_t fragmentBefore = shaderCompileCount("raycast.frag");
    for (const std::uint32_t flags : {0u, kSegmented | 0u, kSegmented | kSmoothBoundaries, kShadingTone | 0u})
        renderer.program(ShaderVariant{flags});
    renderer.program(ShaderVariant{kSegmented}); // cached
    EXPECT_EQ(shaderCompileCount("raycast.frag"), fragmentBefore + 4);
    EXPECT_EQ(shaderCompileCount("fullscreen.vert"), vertexBefore + 1);
}

TEST(RayCastProgram, BindingsBindEachEffectsUnitsAndUnbindEveryOneAfterwards)
{
    context();
    const gl::Shader vertex = compileShader(GL_VERTEX_SHADER, "fullscreen.vert", {});
    const auto texture = [](GLenum target) {
        gl::Texture t = gl::createTexture(target);
        if (target == GL_TEXTURE_2D)
            glTextureStorage2D(t.id(), 1, GL_RGBA8, 1, 1);
        return t;
    };
    const gl::Texture entry = texture(GL_TEXTURE_2D), exit = texture(GL_TEXTURE_2D), color = texture(GL_TEXTURE_2D);
    const gl::Texture intensity = texture(GL_TEXTURE_3D), tf = texture(GL_TEXTURE_2D_ARRAY);
    const gl::Texture tfSegments = texture(GL_TEXTURE_BUFFER), labels = texture(GL_TEXTURE_3D);
    const gl::Texture labelShare = texture(GL_TEXTURE_3D), segmentImportance = texture(GL_TEXTURE_BUFFER);
    const gl::Texture occupancy = texture(GL_TEXTURE_3D), blockImportance = texture(GL_TEXTURE_3D);
    gl::Texture id = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(id.id(), 1, GL_RG32UI, 1, 1);
    const RenderSettings settings;
    std::uint32_t units = 0;
    // Smooth boundaries, importance with every measure, skipping, lens, both silhouette effects, on
    // the compute path with the ID map: every unit but the nearest labels', and both images.
    {
        const RayCastProgram program(ShaderVariant{kSegmented | kShadingTone | kImportance | kMeasureIntensity |
                                                   kMeasureGradient | kMeasureSilhouette | kMeasureSegment |
                                                   kMeasureBackground | kLens | kIdOutput | kSilhouetteDarkening |
                                                   kEmptySpaceSkipping | kSmoothBoundaries},
                                     true, 0);
        RayCastBindings bind(program);
        bind.ray({}, settings, entry.id(), exit.id(), intensity.id());
        bind.classification(tf.id(), 1, tfSegments.id());
        EXPECT_THROW(bind.nearestLabels(labels.id()), std::logic_error); // smooth boundaries read no nearest label
        bind.smoothBoundaries(labelShare.id());
        bind.gradient(glm::mat3(1.0f), settings);
        bind.shading(settings);
        bind.silhouette(settings);
        bind.darkening(settings);
        bind.importance(settings, 1.0, 0.01);
        bind.segmentMeasure(segmentImportance.id());
        bind.lens(glm::vec4(1.0f));
        EXPECT_THROW(bind.checkComplete(), std::logic_error); // skipping, cuts and the compute targets are missing
        CutFrame tooMany;
        tooMany.planes.assign(kMaxClipHalfSpaces + 1, glm::dvec4(0.0));
        EXPECT_THROW(bind.cuts(tooMany), std::logic_error); // more planes than u_clipPlanes holds
        bind.cuts(CutFrame{});
        bind.emptySpaceSkipping(occupancy.id(), blockImportance.id());
        bind.computeTargets(glm::ivec4(0, 0, 1, 1), color.id(), id.id());
        EXPECT_NO_THROW(bind.checkComplete());
        EXPECT_EQ(boundOn(VES_UNIT_BLOCK_IMPORTANCE), static_cast<GLint>(blockImportance.id()));
        EXPECT_EQ(boundOn(VES_UNIT_LABEL_SHARE), static_cast<GLint>(labelShare.id()));
        EXPECT_EQ(boundOn(VES_UNIT_TF_SEGMENTS), static_cast<GLint>(tfSegments.id()));
        EXPECT_EQ(imageOn(VES_IMAGE_COLOR), static_cast<GLint>(color.id()));
        EXPECT_EQ(imageOn(VES_IMAGE_ID), static_cast<GLint>(id.id()));
        units |= bind.textureUnits();
    }
    for (GLuint unit = 0; unit < 16; ++unit)
        EXPECT_EQ(boundOn(unit), 0) << "unit " << unit << " still bound";
    EXPECT_EQ(imageOn(VES_IMAGE_COLOR), 0);
    EXPECT_EQ(imageOn(VES_IMAGE_ID), 0);
    // Voxel boundaries on the fragment path: the nearest labels' unit; the lens is not read.
    {
        const RayCastProgram program(ShaderVariant{kSegmented}, false, vertex.id());
        RayCastBindings bind(program);
        bind.ray({}, settings, entry.id(), exit.id(), intensity.id());
        bind.classification(tf.id(), 1, tfSegments.id());
        EXPECT_THROW(bind.lens(glm::vec4(1.0f)), std::logic_error);
        EXPECT_THROW(bind.checkComplete(), std::logic_error);
        bind.nearestLabels(labels.id());
        EXPECT_THROW(bind.checkComplete(), std::logic_error); // every variant reads the cuts
        bind.cuts(CutFrame{});
        EXPECT_NO_THROW(bind.checkComplete());
        EXPECT_EQ(boundOn(VES_UNIT_LABELS), static_cast<GLint>(labels.id()));
        units |= bind.textureUnits();
    }
    EXPECT_EQ(units, (1u << VES_UNIT_COUNT) - 1); // every unit of units.glsl, 7 to 9 included
    for (GLuint unit = 0; unit < 16; ++unit)
        EXPECT_EQ(boundOn(unit), 0) << "unit " << unit << " still bound";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}
