#include "render/RayCastProgram.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "core/raycast/OccupancyGrid.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/ShaderProgram.hpp"

// The ray-cast program's texture and image units, shared with the GLSL (VES_UNIT_*, VES_IMAGE_*).
#include "../../shaders/lib/units.glsl"

static_assert(VES_UNIT_COUNT <= ves::gl::kGuardedTextureUnits,
              "StateGuard must restore every unit the ray caster binds");
static_assert(VES_UNIT_COUNT <= 32, "RayCastBindings keeps the bound units in 32 bits");

namespace ves {

namespace {

// Which variants read a uniform: the conditions under which the GLSL's code reads it (after the
// stubs of the effects that are off are folded away), not merely declares it.
using ReadBy = bool (*)(const ShaderVariant&, bool compute);

bool always(const ShaderVariant&, bool)
{
    return true;
}
bool computePath(const ShaderVariant&, bool compute)
{
    return compute;
}
bool computeWithId(const ShaderVariant& v, bool compute)
{
    return compute && v.has(kIdOutput);
}
bool dimsRead(const ShaderVariant& v, bool) // labels, gradients and block lookups
{
    return v.has(kSegmented) || v.needsGradient() || v.has(kEmptySpaceSkipping);
}
bool nearestLabels(const ShaderVariant& v, bool)
{
    return v.has(kSegmented) && !v.has(kSmoothBoundaries);
}
bool smoothBoundaries(const ShaderVariant& v, bool)
{
    return v.has(kSmoothBoundaries);
}
bool gradient(const ShaderVariant& v, bool)
{
    return v.needsGradient();
}
// |g| / scale feeds the gradient and silhouette measures and the darkening; the smooth boundaries'
// membership gradient is scaled by it.
bool gradientScaleRead(const ShaderVariant& v, bool)
{
    return v.has(kMeasureGradient) || v.has(kMeasureSilhouette) || v.has(kSilhouetteDarkening) ||
           (v.has(kSmoothBoundaries) && v.needsGradient());
}
bool shaded(const ShaderVariant& v, bool)
{
    return v.has(kShadingBlinnPhong) || v.has(kShadingTone);
}
bool tone(const ShaderVariant& v, bool)
{
    return v.has(kShadingTone);
}
bool silhouette(const ShaderVariant& v, bool)
{
    return v.has(kMeasureSilhouette) || v.has(kSilhouetteDarkening);
}
bool darkening(const ShaderVariant& v, bool)
{
    return v.has(kSilhouetteDarkening);
}
bool lens(const ShaderVariant& v, bool)
{
    return v.has(kLens);
}
bool importance(const ShaderVariant& v, bool)
{
    return v.has(kImportance);
}
bool weightsRead(const ShaderVariant& v, bool) // u_weights: the terms of the sample measures
{
    return v.has(kMeasureIntensity) || v.has(kMeasureGradient) || v.has(kMeasureSilhouette) || v.has(kMeasureSegment);
}
bool backgroundMeasure(const ShaderVariant& v, bool)
{
    return v.has(kMeasureBackground);
}
bool segmentMeasure(const ShaderVariant& v, bool)
{
    return v.has(kMeasureSegment);
}
bool emptySpaceSkipping(const ShaderVariant& v, bool)
{
    return v.has(kEmptySpaceSkipping);
}
bool importanceSkipping(const ShaderVariant& v, bool)
{
    return v.has(kEmptySpaceSkipping) && v.has(kImportance);
}

struct UniformSpec {
    RayUniform uniform;
    const char* name;
    ReadBy readBy;
};

// Every uniform of shaders/lib/raymarch.glsl and raycast.comp other than the samplers and images,
// in RayUniform order.
constexpr UniformSpec kUniforms[] = {
    {RayUniform::ClipToTexture, "u_clipToTexture", always},
    {RayUniform::TextureToWorldDir, "u_textureToWorldDir", always},
    {RayUniform::Dims, "u_dims", dimsRead},
    {RayUniform::StepMm, "u_stepMm", always},
    {RayUniform::ErtThreshold, "u_ertThreshold", always},
    {RayUniform::Jitter, "u_jitter", always},
    {RayUniform::Background, "u_background", always},
    {RayUniform::TfRowsPerLayer, "u_tfRowsPerLayer", always},
    {RayUniform::TfWidth, "u_tfWidth", always},
    {RayUniform::GradientToWorld, "u_gradientToWorld", gradient},
    {RayUniform::GradientScale, "u_gradientScale", gradientScaleRead},
    {RayUniform::LightingAmbient, "u_lighting.ambient", shaded},
    {RayUniform::LightingDiffuse, "u_lighting.diffuse", shaded},
    {RayUniform::LightingSpecular, "u_lighting.specular", shaded},
    {RayUniform::LightingShininess, "u_lighting.shininess", shaded},
    {RayUniform::ToneWarm, "u_tone.warm", tone},
    {RayUniform::ToneCool, "u_tone.cool", tone},
    {RayUniform::ToneWarmFactor, "u_tone.warmFactor", tone},
    {RayUniform::ToneCoolFactor, "u_tone.coolFactor", tone},
    {RayUniform::Silhouette, "u_silhouette", silhouette},
    {RayUniform::SilhouetteDarkening, "u_silhouetteDarkening", darkening},
    {RayUniform::Lens, "u_lens", lens},
    {RayUniform::WeightGlobal, "u_weightGlobal", importance},
    {RayUniform::Weights, "u_weights", weightsRead},
    {RayUniform::ImportanceBound, "u_importanceBound", importance},
    {RayUniform::ImportanceSlack, "u_importanceSlack", importance},
    {RayUniform::WeightBackground, "u_weightBackground", backgroundMeasure},
    {RayUniform::BlockVoxels, "u_blockVoxels", emptySpaceSkipping},
    {RayUniform::Tile, "u_tile", computePath},
    {RayUniform::ClipPlanes, "u_clipPlanes[0]", always},
    {RayUniform::ClipPlaneCount, "u_clipPlaneCount", always},
    {RayUniform::Cap, "u_cap", always},
};
static_assert(std::size(kUniforms) == static_cast<std::size_t>(RayUniform::Count), "one entry per RayUniform");
static_assert(
    [] {
        for (std::size_t i = 0; i < std::size(kUniforms); ++i)
            if (static_cast<std::size_t>(kUniforms[i].uniform) != i)
                return false;
        return true;
    }(),
    "kUniforms is in RayUniform order");

struct UnitSpec {
    GLint unit;
    const char* name;
    ReadBy readBy;
};

constexpr UnitSpec kSamplers[] = {
    {VES_UNIT_ENTRY, "u_entry", always},
    {VES_UNIT_EXIT, "u_exit", always},
    {VES_UNIT_INTENSITY, "u_intensity", always},
    {VES_UNIT_TF, "u_tf", always},
    {VES_UNIT_LABELS, "u_labels", nearestLabels},
    {VES_UNIT_SEGMENT_IMPORTANCE, "u_segmentImportance", segmentMeasure},
    {VES_UNIT_OCCUPANCY, "u_occupancy", emptySpaceSkipping},
    {VES_UNIT_BLOCK_IMPORTANCE, "u_blockImportance", importanceSkipping},
    {VES_UNIT_LABEL_SHARE, "u_labelShare", smoothBoundaries},
    {VES_UNIT_TF_SEGMENTS, "u_tfSegments", always},
};
static_assert(
    [] {
        std::uint32_t units = 0;
        for (const UnitSpec& s : kSamplers)
            units |= 1u << s.unit;
        return std::size(kSamplers) == VES_UNIT_COUNT && units == (1u << VES_UNIT_COUNT) - 1;
    }(),
    "one sampler per texture unit of units.glsl");

constexpr UnitSpec kImages[] = {
    {VES_IMAGE_COLOR, "u_colorImage", computePath},
    {VES_IMAGE_ID, "u_idImage", computeWithId},
};

gl::Program linkVariant(const ShaderVariant& variant, bool compute, GLuint fullscreenVertex,
                        SmoothWordFormat smoothWords)
{
    if (const std::string why = variant.invalidReason(); !why.empty())
        throw std::runtime_error("invalid shader variant " + variant.name() + ": " + why);
    std::vector<std::string> defines = variant.defines();
    if (variant.has(kSmoothBoundaries) && smoothWords == SmoothWordFormat::Wide)
        defines.emplace_back("SMOOTH_WIDE_WORDS");
    if (compute) {
        const gl::Shader stage = compileShader(GL_COMPUTE_SHADER, "raycast.comp", defines);
        return linkProgram({stage.id()}, "raycast.comp (variant " + variant.name() + ")");
    }
    const gl::Shader stage = compileShader(GL_FRAGMENT_SHADER, "raycast.frag", defines);
    return linkProgram({fullscreenVertex, stage.id()},
                       "fullscreen.vert + raycast.frag (variant " + variant.name() + ")");
}

// The condition of a uniform, sampler or image of the tables; null for a name they lack.
ReadBy readByOf(const std::string& name)
{
    for (const UniformSpec& spec : kUniforms)
        if (name == spec.name)
            return spec.readBy;
    for (const UnitSpec& spec : kSamplers)
        if (name == spec.name)
            return spec.readBy;
    for (const UnitSpec& spec : kImages)
        if (name == spec.name)
            return spec.readBy;
    return nullptr;
}

std::string join(const std::vector<std::string>& items)
{
    std::string out;
    for (const std::string& item : items)
        out += (out.empty() ? "" : "; ") + item;
    return out;
}

} // namespace

RayCastProgram::RayCastProgram(const ShaderVariant& variant, bool compute, GLuint fullscreenVertex,
                               SmoothWordFormat smoothWords)
    : m_variant(variant), m_compute(compute), m_program(linkVariant(variant, compute, fullscreenVertex, smoothWords))
{
    const GLuint p = m_program.id();
    std::vector<std::string> problems;
    m_locations.fill(-1);
    for (const UniformSpec& spec : kUniforms) {
        if (!spec.readBy(variant, compute))
            continue;
        const GLint location = glGetUniformLocation(p, spec.name);
        if (location < 0)
            problems.push_back(std::string("the table's uniform ") + spec.name +
                               " is not an active uniform of the GLSL (misspelt, or read under another condition)");
        m_locations[static_cast<std::size_t>(spec.uniform)] = location;
    }
    // The clip planes' array must hold what the cuts can produce (core/model/Cuts.hpp).
    if (const GLuint index = glGetProgramResourceIndex(p, GL_UNIFORM, "u_clipPlanes[0]"); index != GL_INVALID_INDEX) {
        const GLenum property = GL_ARRAY_SIZE;
        GLint size = 0;
        glGetProgramResourceiv(p, GL_UNIFORM, index, 1, &property, 1, nullptr, &size);
        if (size != static_cast<GLint>(kMaxClipHalfSpaces))
            problems.push_back("u_clipPlanes holds " + std::to_string(size) + " planes in the GLSL, the cuts need " +
                               std::to_string(kMaxClipHalfSpaces));
    }
    const auto checkUnits = [&](const auto& specs) {
        for (const UnitSpec& spec : specs) {
            if (!spec.readBy(variant, compute))
                continue;
            const GLint location = glGetUniformLocation(p, spec.name);
            GLint unit = -1;
            if (location < 0) {
                problems.push_back(std::string("the table's sampler or image ") + spec.name +
                                   " is not active in the GLSL (misspelt, or read under another condition)");
                continue;
            }
            glGetUniformiv(p, location, &unit); // a sampler's or image's value is its unit
            if (unit != spec.unit)
                problems.push_back(std::string(spec.name) + " is bound to unit " + std::to_string(unit) +
                                   " in the GLSL, to unit " + std::to_string(spec.unit) + " in the renderer");
        }
    };
    checkUnits(kSamplers);
    checkUnits(kImages);
    // Every active uniform must be one the renderer knows (else nothing would ever set it).
    GLint active = 0, maxLength = 0;
    glGetProgramInterfaceiv(p, GL_UNIFORM, GL_ACTIVE_RESOURCES, &active);
    glGetProgramInterfaceiv(p, GL_UNIFORM, GL_MAX_NAME_LENGTH, &maxLength);
    std::string buffer(static_cast<std::size_t>(std::max(maxLength, 1)), '\0');
    for (GLint i = 0; i < active; ++i) {
        GLsizei length = 0;
        glGetProgramResourceName(p, GL_UNIFORM, static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length,
                                 buffer.data());
        const std::string name(buffer.data(), static_cast<std::size_t>(length));
        const ReadBy readBy = readByOf(name);
        if (!readBy)
            problems.push_back("the GLSL's active uniform " + name + " is not in the renderer's table");
        else if (!readBy(variant, compute))
            m_activeOutsideCondition.push_back(name);
    }
    if (!problems.empty())
        throw std::runtime_error("ray-cast program " + variant.name() + (compute ? " (compute path)" : "") +
                                 " does not match src/render/RayCastProgram.cpp: " + join(problems));
}

namespace {

struct HelperSpec {
    RayCastBindings::Helper helper;
    const char* name;
    ReadBy neededBy;
};

constexpr HelperSpec kHelpers[] = {
    {RayCastBindings::kRayHelper, "ray", always},
    {RayCastBindings::kClassificationHelper, "classification", always},
    {RayCastBindings::kNearestLabelsHelper, "nearestLabels", nearestLabels},
    {RayCastBindings::kSmoothBoundariesHelper, "smoothBoundaries", smoothBoundaries},
    {RayCastBindings::kGradientHelper, "gradient", gradient},
    {RayCastBindings::kShadingHelper, "shading", shaded},
    {RayCastBindings::kSilhouetteHelper, "silhouette", silhouette},
    {RayCastBindings::kDarkeningHelper, "darkening", darkening},
    {RayCastBindings::kImportanceHelper, "importance", importance},
    {RayCastBindings::kSegmentMeasureHelper, "segmentMeasure", segmentMeasure},
    {RayCastBindings::kLensHelper, "lens", lens},
    {RayCastBindings::kEmptySpaceSkippingHelper, "emptySpaceSkipping", emptySpaceSkipping},
    {RayCastBindings::kComputeTargetsHelper, "computeTargets", computePath},
    {RayCastBindings::kCutsHelper, "cuts", always},
};

const char* helperName(RayCastBindings::Helper helper)
{
    for (const HelperSpec& spec : kHelpers)
        if (spec.helper == helper)
            return spec.name;
    return "?";
}

} // namespace

RayCastBindings::RayCastBindings(const RayCastProgram& program) : m_program(program)
{
    for (const HelperSpec& spec : kHelpers)
        if (spec.neededBy(program.variant(), program.compute()))
            m_needed |= spec.helper;
}

RayCastBindings::~RayCastBindings()
{
    for (GLuint unit = 0; unit < 32; ++unit) {
        if (m_textureUnits & (1u << unit))
            glBindTextureUnit(unit, 0);
        if (m_imageUnits & (1u << unit))
            glBindImageTexture(unit, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    }
}

void RayCastBindings::begin(Helper helper)
{
    if (!(m_needed & helper))
        throw std::logic_error(std::string("RayCastBindings::") + helperName(helper) + " called for variant " +
                               m_program.variant().name() + ", which does not read it");
    m_done |= helper;
}

void RayCastBindings::checkComplete() const
{
    std::string missing;
    for (const HelperSpec& spec : kHelpers)
        if ((m_needed & spec.helper) && !(m_done & spec.helper))
            missing += std::string(missing.empty() ? "" : ", ") + spec.name;
    if (!missing.empty())
        throw std::logic_error("RayCastBindings for variant " + m_program.variant().name() +
                               (m_program.compute() ? " (compute path)" : "") + " lack " + missing);
}

void RayCastBindings::bindTexture(GLuint unit, GLuint texture)
{
    if (texture == 0)
        throw std::logic_error("RayCastBindings: no texture for unit " + std::to_string(unit));
    glBindTextureUnit(unit, texture);
    m_textureUnits |= 1u << unit;
}

void RayCastBindings::bindImage(GLuint unit, GLuint texture, GLenum format)
{
    if (texture == 0)
        throw std::logic_error("RayCastBindings: no texture for image unit " + std::to_string(unit));
    glBindImageTexture(unit, texture, 0, GL_FALSE, 0, GL_WRITE_ONLY, format);
    m_imageUnits |= 1u << unit;
}

namespace {

// glProgramUniform* on a RayCastProgram; a location of -1 (a uniform the variant does not read)
// is ignored by GL.
struct Setter {
    const RayCastProgram& program;

    void operator()(RayUniform u, float v) const { glProgramUniform1f(program.id(), program.location(u), v); }
    void operator()(RayUniform u, double v) const { (*this)(u, static_cast<float>(v)); }
    void operator()(RayUniform u, int v) const { glProgramUniform1i(program.id(), program.location(u), v); }
    void operator()(RayUniform u, const glm::vec3& v) const
    {
        glProgramUniform3fv(program.id(), program.location(u), 1, glm::value_ptr(v));
    }
    void operator()(RayUniform u, const glm::vec4& v) const
    {
        glProgramUniform4fv(program.id(), program.location(u), 1, glm::value_ptr(v));
    }
    void operator()(RayUniform u, const glm::ivec3& v) const
    {
        glProgramUniform3iv(program.id(), program.location(u), 1, glm::value_ptr(v));
    }
    void operator()(RayUniform u, const glm::ivec4& v) const
    {
        glProgramUniform4iv(program.id(), program.location(u), 1, glm::value_ptr(v));
    }
    void operator()(RayUniform u, const glm::mat3& m) const
    {
        glProgramUniformMatrix3fv(program.id(), program.location(u), 1, GL_FALSE, glm::value_ptr(m));
    }
    void operator()(RayUniform u, const glm::mat4& m) const
    {
        glProgramUniformMatrix4fv(program.id(), program.location(u), 1, GL_FALSE, glm::value_ptr(m));
    }
};

} // namespace

void RayCastBindings::ray(const RayGeometry& geometry, const RenderSettings& settings, GLuint entry, GLuint exit,
                          GLuint intensity)
{
    begin(kRayHelper);
    const Setter set{m_program};
    set(RayUniform::ClipToTexture, geometry.clipToTexture);
    set(RayUniform::TextureToWorldDir, geometry.textureToWorldDir);
    set(RayUniform::Dims, geometry.dims);
    set(RayUniform::StepMm, geometry.stepMm);
    set(RayUniform::ErtThreshold, settings.ertThreshold);
    set(RayUniform::Jitter, settings.jitter ? 1 : 0);
    set(RayUniform::Background, settings.background);
    bindTexture(VES_UNIT_ENTRY, entry);
    bindTexture(VES_UNIT_EXIT, exit);
    bindTexture(VES_UNIT_INTENSITY, intensity);
}

void RayCastBindings::classification(GLuint tf, int rowsPerLayer, GLuint tfSegments)
{
    begin(kClassificationHelper);
    const Setter set{m_program};
    set(RayUniform::TfRowsPerLayer, rowsPerLayer);
    set(RayUniform::TfWidth, kTfWidth);
    bindTexture(VES_UNIT_TF, tf);
    bindTexture(VES_UNIT_TF_SEGMENTS, tfSegments);
}

void RayCastBindings::nearestLabels(GLuint labels)
{
    begin(kNearestLabelsHelper);
    bindTexture(VES_UNIT_LABELS, labels);
}

void RayCastBindings::smoothBoundaries(GLuint labelShare)
{
    begin(kSmoothBoundariesHelper);
    bindTexture(VES_UNIT_LABEL_SHARE, labelShare);
}

void RayCastBindings::gradient(const glm::mat3& gradientToWorld, const RenderSettings& settings)
{
    begin(kGradientHelper);
    const Setter set{m_program};
    set(RayUniform::GradientToWorld, gradientToWorld);
    // The CT texture holds HU normalized over the TF domain.
    set(RayUniform::GradientScale, settings.gradientFullScaleHuPerMm / (kTfMaxHu - kTfMinHu));
}

void RayCastBindings::shading(const RenderSettings& settings)
{
    begin(kShadingHelper);
    const Setter set{m_program};
    set(RayUniform::LightingAmbient, settings.ambient);
    set(RayUniform::LightingDiffuse, settings.diffuse);
    set(RayUniform::LightingSpecular, settings.specular);
    set(RayUniform::LightingShininess, settings.shininess);
    set(RayUniform::ToneWarm, settings.warmColor);
    set(RayUniform::ToneCool, settings.coolColor);
    set(RayUniform::ToneWarmFactor, settings.warmFactor);
    set(RayUniform::ToneCoolFactor, settings.coolFactor);
}

void RayCastBindings::silhouette(const RenderSettings& settings)
{
    begin(kSilhouetteHelper);
    const Setter set{m_program};
    set(RayUniform::Silhouette,
        glm::vec3(glm::dvec3(settings.silhouetteS1, settings.silhouetteS2, settings.silhouetteP)));
}

void RayCastBindings::darkening(const RenderSettings& settings)
{
    begin(kDarkeningHelper);
    const Setter set{m_program};
    set(RayUniform::SilhouetteDarkening, settings.silhouetteDarkening);
}

void RayCastBindings::importance(const RenderSettings& settings, double bound, double slack)
{
    begin(kImportanceHelper);
    const Setter set{m_program};
    const ImportanceWeights& w = settings.weights;
    set(RayUniform::WeightGlobal, w.global);
    set(RayUniform::Weights, glm::vec4(glm::dvec4(w.intensity, w.gradient, w.silhouette, w.segment)));
    set(RayUniform::WeightBackground, w.background);
    set(RayUniform::ImportanceBound, bound);
    set(RayUniform::ImportanceSlack, slack);
}

void RayCastBindings::segmentMeasure(GLuint segmentImportance)
{
    begin(kSegmentMeasureHelper);
    bindTexture(VES_UNIT_SEGMENT_IMPORTANCE, segmentImportance);
}

void RayCastBindings::lens(const glm::vec4& lensPx)
{
    begin(kLensHelper);
    const Setter set{m_program};
    set(RayUniform::Lens, lensPx);
}

void RayCastBindings::emptySpaceSkipping(GLuint occupancy, GLuint blockImportance)
{
    begin(kEmptySpaceSkippingHelper);
    const Setter set{m_program};
    set(RayUniform::BlockVoxels, static_cast<float>(OccupancyGrid::kBlockVoxels));
    bindTexture(VES_UNIT_OCCUPANCY, occupancy);
    if (m_program.variant().has(kImportance))
        bindTexture(VES_UNIT_BLOCK_IMPORTANCE, blockImportance);
    else if (blockImportance != 0)
        throw std::logic_error("RayCastBindings::emptySpaceSkipping: block importance without IMPORTANCE");
}

void RayCastBindings::cuts(const CutFrame& frame)
{
    begin(kCutsHelper);
    if (frame.planes.size() > kMaxClipHalfSpaces)
        throw std::logic_error("RayCastBindings::cuts: " + std::to_string(frame.planes.size()) +
                               " clip planes, the shader holds " + std::to_string(kMaxClipHalfSpaces));
    std::vector<glm::vec4> planes(kMaxClipHalfSpaces, glm::vec4(0.0f));
    for (std::size_t i = 0; i < frame.planes.size(); ++i)
        planes[i] = glm::vec4(frame.planes[i]);
    glProgramUniform4fv(m_program.id(), m_program.location(RayUniform::ClipPlanes), static_cast<GLsizei>(planes.size()),
                        glm::value_ptr(planes[0]));
    const Setter set{m_program};
    set(RayUniform::ClipPlaneCount, static_cast<int>(frame.planes.size()));
    set(RayUniform::Cap, glm::vec4(frame.cap));
}

void RayCastBindings::computeTargets(const glm::ivec4& tile, GLuint colorImage, GLuint idImage)
{
    begin(kComputeTargetsHelper);
    const Setter set{m_program};
    set(RayUniform::Tile, tile);
    bindImage(VES_IMAGE_COLOR, colorImage, GL_RGBA8);
    if (m_program.variant().has(kIdOutput))
        bindImage(VES_IMAGE_ID, idImage, GL_RG32UI);
}

} // namespace ves
