#pragma once
// Draws a scene into a framebuffer the caller provides (with a current GL 4.5 context):
// entry/exit pass from the volume's box, then single-pass ray casting (R1, R2, R5).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/model/Scene.hpp"
#include "core/model/Volume.hpp"
#include "core/raycast/OccupancyGrid.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/GlObjects.hpp"
#include "render/RayCastProgram.hpp"

namespace ves {

struct RenderTarget {
    GLuint framebuffer = 0; // 0 = default framebuffer
    int width = 0;
    int height = 0;
};

// Which shader marches the rays: the fragment path (a full-screen triangle) or the compute path
// (GL 4.3, one invocation per pixel writing images). Auto picks per device: compute on NVIDIA,
// where only part of the chip runs fragment shaders, fragment elsewhere (llvmpipe, Mesa).
enum class RayMarchPath { Auto, Fragment, Compute };
std::string toString(RayMarchPath path);

struct RenderOptions {
    bool idMap = false;           // also write the ID map (R8), read back with VolumeRenderer::readIdMap
    double resolutionScale = 1.0; // (0, 1]: render at this fraction of the target size, then upscale (R10)
    double sampleScale = 1.0;     // (0, 1]: fraction of the scene's samples per voxel (R10)
    RayMarchPath path = RayMarchPath::Auto;
    // Progressive frames (R10): x, y, width, height in target pixels (origin bottom left); only the
    // tile's pixels of the target and of the ID map are written, the rest keep what they had, so a
    // frame can be built up tile by tile across calls with the same scene. Width or height 0: the
    // whole target. Ignored at reduced resolution (resolutionScale < 1), which renders whole.
    glm::ivec4 tilePx{0};
};

// Per pixel, row 0 at the top and row-major like IdImage and the PNG (readIdMap turns GL's
// bottom-first rows over): the segment contributing most to the colour (0 = none) and the
// distance in mm along the ray from its entry into the volume to that sample (-1 = none).
struct IdMap {
    int width = 0, height = 0;
    std::vector<std::uint32_t> segment;
    std::vector<float> depthMm;
};

class VolumeRenderer {
public:
    struct Limits {
        // Volume textures together (the CT, its gradient, labels, smooth-boundary words): 2 GiB
        // holds a 512 x 512 x 400 CT with its labels at full resolution (18 bytes per voxel). A
        // volume is downsampled until it fits, or to one voxel: a labelled one never fits below
        // 4106 bytes (one 8^3 brick of smooth-boundary words and one voxel's 10 bytes).
        std::uint64_t gpuBudgetBytes = std::uint64_t(2048) << 20;
    };

    VolumeRenderer();
    ~VolumeRenderer();
    VolumeRenderer(const VolumeRenderer&) = delete;
    VolumeRenderer& operator=(const VolumeRenderer&) = delete;

    // Uploads the data (downsampled when it exceeds the 3D texture limit or the budget).
    // Throws std::runtime_error for GPU failures (out of memory included).
    void setData(const Volume& ct, const LabelMap* labels, const Limits& limits);
    void setData(const Volume& ct, const LabelMap* labels) { setData(ct, labels, Limits{}); }
    bool hasData() const { return m_dims.x > 0; }
    // Factor by which the upload was downsampled per axis (1 = full resolution).
    int downsampleFactor() const { return m_downsample; }

    void render(const Scene& scene, const RenderTarget& target, const RenderOptions& options = {});
    // The ID map of the last render that asked for one.
    IdMap readIdMap() const;
    // Bytes the GPU holds for the TF table of the last frame (rows and per-segment entries,
    // core/TfTable.hpp): proportional to the segments present, a few rows when they share opacities.
    std::size_t tfTextureBytes() const;
    // Rows and layers of that table (for tests).
    const TfTable& tfTable() const { return m_tfTable; }
    // What the GPU holds now, in bytes, from the textures' sizes and formats: per voxel of the
    // uploaded grid (the CT, R16; its central differences, RGB16_SNORM; the label texture, R16UI;
    // the smooth-boundary words, RG32UI, built on the first smooth frame), per block of the occupancy grid (visibility
    // R8, importance bounds R32F), per pixel of the last targets (entry and exit RGBA32F, the ID map RGBA8 + RG32UI,
    // the reduced-resolution colour RGBA8), and the TF table.
    struct GpuMemory {
        std::uint64_t voxels = 0; // of the uploaded (possibly downsampled) grid
        std::uint64_t ctBytes = 0, gradientBytes = 0, labelBytes = 0, smoothBoundaryBytes = 0;
        std::uint64_t blockBytes = 0, pixelBytes = 0, tfBytes = 0;
        std::uint64_t totalBytes() const
        {
            return ctBytes + gradientBytes + labelBytes + smoothBoundaryBytes + blockBytes + pixelBytes + tfBytes;
        }
    };
    GpuMemory gpuMemory() const;
    // Fraction of occupancy blocks the current TFs and visibility leave empty.
    double emptyBlockFraction() const { return m_emptyBlockFraction; }
    // The variant the last frame used (for tests and benchmarks).
    // The format of the smooth-boundary words of the data set (Compact unless a label is 512 or more).
    SmoothWordFormat smoothWords() const { return m_smoothWords; }
    ShaderVariant lastVariant() const { return m_lastVariant; }
    // Compiles (or takes from the cache) a variant, checked against its uniform table
    // (render/RayCastProgram.hpp); throws for invalid ones naming the reason.
    const RayCastProgram& program(const ShaderVariant& variant, bool compute = false);
    // The texture units the last frame's ray-cast pass bound (bit i = unit i); all of them are
    // unbound again, and the host's bindings restored, before render returns.
    std::uint32_t lastFrameTextureUnits() const { return m_lastTextureUnits; }
    // The path Auto resolves to on this context's device, and the path of the last frame.
    RayMarchPath autoPath() const { return m_autoPath; }
    RayMarchPath lastPath() const { return m_lastPath; }

    // World-space bounding sphere of the volume (for cameras and standard views).
    glm::dvec3 centreMm() const { return m_centreMm; }
    double radiusMm() const { return m_radiusMm; }
    // Texture space [0,1]^3 to world mm.
    const glm::dmat4& textureToWorld() const { return m_textureToWorld; }

private:
    void renderDirect(const Scene& scene, const RenderTarget& target, const RenderOptions& options);
    void ensureTargets(int width, int height, bool idMap);
    void updateSegmentImportance(const Scene& scene);
    void updateTf(const Scene& scene, double stepMm);
    void updateBlockImportance(const Scene& scene, const ShaderVariant& variant);
    GLuint labelShare(); // m_labelShare, built on first use

    glm::ivec3 m_dims{0};
    int m_downsample = 1;
    double m_minSpacingMm = 1.0;
    glm::dmat4 m_textureToWorld{1.0};
    glm::dvec3 m_centreMm{0.0};
    double m_radiusMm = 1.0;
    bool m_segmented = false;

    gl::Texture m_intensity, m_labels, m_tf, m_entry, m_exit;
    gl::Texture m_segmentImportance, m_idColor, m_id, m_occupancy;
    gl::Texture m_tfSegments;                                // buffer texture over m_tfSegmentBuffer
    gl::Buffer m_tfSegmentBuffer, m_segmentImportanceBuffer; // RGBA32F entries, R32F importances
    std::size_t m_tfSegmentCount = 0, m_segmentImportanceCount = 0;
    gl::Texture m_labelShare; // buffer texture, RG32UI per voxel in bricks (SmoothWordOrder::Bricked, m_smoothWords),
    gl::Buffer m_labelShareBuffer;                              // smooth boundaries only; m_labelShareBuffer holds them
    std::vector<std::uint16_t> m_labelVoxels;                   // the uploaded dense labels
    SmoothWordFormat m_smoothWords = SmoothWordFormat::Compact; // of m_labelShare: Wide for labels from 512
    OccupancyGrid m_occupancyGrid;
    double m_emptyBlockFraction = 0.0;
    // Per-block importance bounds (importance-aware early exit), redone when the TFs, the
    // weights or the segments' importances change.
    gl::Texture m_blockImportance;
    ImportanceMeasureBound m_blockImportanceMeasure;
    std::uint64_t m_tfUploads = 0, m_blockImportanceTfUploads = ~std::uint64_t(0);
    gl::Framebuffer m_entryExitFbo, m_idFbo, m_scaledFbo;
    gl::Texture m_scaledColor;
    int m_scaledWidth = 0, m_scaledHeight = 0;
    int m_idWidth = 0, m_idHeight = 0;
    ShaderVariant m_lastVariant;
    gl::Buffer m_boxVertices, m_boxIndices;
    gl::VertexArray m_boxVao, m_emptyVao;
    gl::Program m_proxyProgram;
    GLint m_proxyTextureToClip = -1; // its one uniform, looked up once
    gl::Shader m_fullscreenVertex;   // the vertex stage of every fragment-path variant
    // key: variant flags, bit 32 = compute path, bit 33 = wide smooth-boundary words
    std::map<std::uint64_t, RayCastProgram> m_programs;
    std::uint32_t m_lastTextureUnits = 0;
    RayMarchPath m_autoPath = RayMarchPath::Fragment;
    RayMarchPath m_lastPath = RayMarchPath::Fragment;
    int m_targetWidth = 0, m_targetHeight = 0;
    int m_tfRowsPerLayer = 0, m_tfLayers = 0; // the storage of m_tf
    std::uint64_t m_tfRevision = ~std::uint64_t(0);
    double m_tfStepMm = -1.0;
    TfTable m_tfTable; // what m_tf and m_tfSegments hold
};

} // namespace ves
