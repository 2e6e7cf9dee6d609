#pragma once
// The ray-cast program, typed. RayCastProgram is one linked variant of
// shaders/raycast.frag (with the shared full-screen vertex stage) or shaders/raycast.comp; its
// texture and image units are those of shaders/lib/units.glsl, which the GLSL includes too, and its
// uniform locations are looked up once, at link time, from one table (RayCastProgram.cpp) that
// states for each uniform, sampler and image the variants whose GLSL reads it. RayCastBindings sets
// one frame's values on it through one helper per effect and unbinds what it bound afterwards.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/model/Scene.hpp"
#include "core/raycast/CutClipping.hpp"
#include "core/raycast/LabelSmoothing.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/GlObjects.hpp"

namespace ves {

// The uniforms of the ray-cast program other than its samplers and images, in table order.
enum class RayUniform : std::uint8_t {
    ClipToTexture,
    TextureToWorldDir,
    Dims,
    StepMm,
    ErtThreshold,
    Jitter,
    Background,
    TfRowsPerLayer,
    TfWidth,
    GradientToWorld,
    GradientScale,
    LightingAmbient,
    LightingDiffuse,
    LightingSpecular,
    LightingShininess,
    ToneWarm,
    ToneCool,
    ToneWarmFactor,
    ToneCoolFactor,
    Silhouette,
    SilhouetteDarkening,
    Lens,
    WeightGlobal,
    Weights,
    ImportanceBound,
    ImportanceSlack,
    WeightBackground,
    BlockVoxels,
    Tile,
    ClipPlanes,
    ClipPlaneCount,
    Cap,
    Count
};

class RayCastProgram {
public:
    // Compiles and links `variant` on the fragment path (`fullscreenVertex`: the compiled
    // shaders/fullscreen.vert, one for all variants, as no define reaches the vertex stage) or on
    // the compute path (`compute`; pass 0 for the vertex stage), then checks it against the table.
    // The rule: a uniform, sampler or image the table says the variant reads must be active in the
    // linked program, every active one must be in the table, and every sampler and image must be
    // bound to its unit of units.glsl. A name misspelt on either side, a condition that differs
    // from the GLSL's, or a unit that does not match throws std::runtime_error listing each
    // mismatch with the variant; so do invalid variants and compile or link errors. A uniform the
    // table says the variant does not read is not looked up and never set; where a driver keeps
    // one active all the same (dead code it did not remove, harmless), activeOutsideCondition
    // lists it, and on llvmpipe that list is empty for every variant (Variants test).
    // `smoothWords`: the format of the smooth-boundary words (SMOOTH_WIDE_WORDS for Wide; read only with
    // SMOOTH_BOUNDARIES).
    RayCastProgram(const ShaderVariant& variant, bool compute, GLuint fullscreenVertex,
                   SmoothWordFormat smoothWords = SmoothWordFormat::Compact);

    GLuint id() const { return m_program.id(); }
    const ShaderVariant& variant() const { return m_variant; }
    bool compute() const { return m_compute; }
    // -1 where the variant does not read the uniform (glProgramUniform* then ignores the value).
    GLint location(RayUniform uniform) const { return m_locations[static_cast<std::size_t>(uniform)]; }
    const std::vector<std::string>& activeOutsideCondition() const { return m_activeOutsideCondition; }

private:
    ShaderVariant m_variant;
    bool m_compute = false;
    gl::Program m_program;
    std::array<GLint, static_cast<std::size_t>(RayUniform::Count)> m_locations{};
    std::vector<std::string> m_activeOutsideCondition;
};

// The geometry of one frame, which every variant reads.
struct RayGeometry {
    glm::mat4 clipToTexture{1.0f};     // inverse of texture-to-clip
    glm::mat3 textureToWorldDir{1.0f}; // texture-space direction to world mm
    glm::ivec3 dims{0};                // voxels per axis of the uploaded textures
    float stepMm = 1.0f;               // ray step in world mm
};

// One frame's values on a RayCastProgram (current with glUseProgram or not: the uniforms are set
// with glProgramUniform*). One helper per effect: each sets that effect's uniforms and binds its
// textures on their VES_UNIT_* units; the caller calls the helper of every effect its variant has,
// and only those (a helper the variant lacks throws std::logic_error, and so does checkComplete
// when one was left out). Every texture and image unit bound is unbound again on destruction, so
// nothing is left bound in a context that Qt shares.
class RayCastBindings {
public:
    explicit RayCastBindings(const RayCastProgram& program);
    ~RayCastBindings();
    RayCastBindings(const RayCastBindings&) = delete;
    RayCastBindings& operator=(const RayCastBindings&) = delete;

    // Every variant: entry and exit points (2D), the CT (3D), the geometry, and the ERT threshold,
    // jitter and background of the settings.
    void ray(const RayGeometry& geometry, const RenderSettings& settings, GLuint entry, GLuint exit, GLuint intensity);
    // Every variant: the TF rows (2D array, `rowsPerLayer` rows a layer) and the segments' entries
    // (buffer texture), core/raycast/TfTable.hpp.
    void classification(GLuint tf, int rowsPerLayer, GLuint tfSegments);
    // SEGMENTED without SMOOTH_BOUNDARIES: the dense segment index per voxel (R16UI, 3D).
    void nearestLabels(GLuint labels);
    // SMOOTH_BOUNDARIES: the packSmoothLabels words per voxel, in bricks (SmoothWordOrder::Bricked; RG32UI buffer
    // texture), in the format the program was built for.
    void smoothBoundaries(GLuint labelShare);
    // NEEDS_GRADIENT: texture-space gradient to world gradient (inverse transpose of the direction matrix) and the
    // settings' full-scale gradient. (The CT's central differences are in the CT texture that ray() binds.)
    void gradient(const glm::mat3& gradientToWorld, const RenderSettings& settings);
    // SHADING_BLINN_PHONG or SHADING_TONE: the lighting, and the tone's colours.
    void shading(const RenderSettings& settings);
    // MEASURE_SILHOUETTE or SILHOUETTE_DARKENING: s1, s2 and p.
    void silhouette(const RenderSettings& settings);
    // SILHOUETTE_DARKENING: rho.
    void darkening(const RenderSettings& settings);
    // IMPORTANCE: the weights, the frame's importance bound and the early exit's slack
    // (importanceBound and importanceExitSlack, core/raycast/TfTable.hpp).
    void importance(const RenderSettings& settings, double bound, double slack);
    // MEASURE_SEGMENT: the importance per segment (R32F buffer texture).
    void segmentMeasure(GLuint segmentImportance);
    // LENS: centre x, y, radius and soft width, all in pixels.
    void lens(const glm::vec4& lensPx);
    // EMPTY_SPACE_SKIPPING: the reach per block (3D R8UI, OccupancyGrid::emptyReach) and, with IMPORTANCE, the bound on
    // a visible sample's measure per block (3D; pass 0 without IMPORTANCE).
    void emptySpaceSkipping(GLuint occupancy, GLuint blockImportance);
    // Every variant: the cuts' removed half-spaces (texture space, at most kMaxClipHalfSpaces;
    // none when the scene has no cuts) and the cap (core/raycast/CutClipping.hpp).
    void cuts(const CutFrame& frame);
    // Compute path: the tile (x, y, width, height in pixels) and the images it writes: the colour
    // and, with ID_OUTPUT, the ID map.
    void computeTargets(const glm::ivec4& tile, GLuint colorImage, GLuint idImage);

    // Throws std::logic_error naming every helper the variant needs that was not called.
    void checkComplete() const;
    // The texture units bound so far, bit i for unit i.
    std::uint32_t textureUnits() const { return m_textureUnits; }

    // The helpers as flags, for the bookkeeping.
    enum Helper : std::uint32_t {
        kRayHelper = 1u << 0,
        kClassificationHelper = 1u << 1,
        kNearestLabelsHelper = 1u << 2,
        kSmoothBoundariesHelper = 1u << 3,
        kGradientHelper = 1u << 4,
        kShadingHelper = 1u << 5,
        kSilhouetteHelper = 1u << 6,
        kDarkeningHelper = 1u << 7,
        kImportanceHelper = 1u << 8,
        kSegmentMeasureHelper = 1u << 9,
        kLensHelper = 1u << 10,
        kEmptySpaceSkippingHelper = 1u << 11,
        kComputeTargetsHelper = 1u << 12,
        kCutsHelper = 1u << 13,
    };

private:
    void begin(Helper helper);
    void bindTexture(GLuint unit, GLuint texture);
    void bindImage(GLuint unit, GLuint texture, GLenum format);

    const RayCastProgram& m_program;
    std::uint32_t m_needed = 0, m_done = 0; // Helper bits
    std::uint32_t m_textureUnits = 0, m_imageUnits = 0;
};

} // namespace ves
