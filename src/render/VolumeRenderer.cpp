#include "render/VolumeRenderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/raycast/GradientField.hpp"
#include "core/raycast/LabelSmoothing.hpp"
#include "core/util/ParallelFor.hpp"
#include "render/ShaderProgram.hpp"

namespace ves {

namespace {

// What the volume textures take per voxel of the uploaded grid (the budget and gpuMemory): the CT
// (R16), its central differences (RGB16_SNORM), the label texture (R16UI) and the smooth-boundary
// words (RG32UI, per voxel of the grid padded to whole bricks: smoothBrickedVoxelCount).
constexpr std::uint64_t kCtBytesPerVoxel = 2, kGradientBytesPerVoxel = 6, kLabelBytesPerVoxel = 2,
                        kSmoothBoundaryBytesPerVoxel = 8;

std::uint16_t normalizedHu(float hu)
{
    const double t = std::clamp((static_cast<double>(hu) - kTfMinHu) / (kTfMaxHu - kTfMinHu), 0.0, 1.0);
    return static_cast<std::uint16_t>(std::lround(t * 65535.0));
}

glm::mat4 toFloat(const glm::dmat4& m)
{
    return glm::mat4(m);
}

} // namespace

VolumeRenderer::VolumeRenderer()
{
    gl::requireGl45("The volume renderer");
    static const std::array<float, 24> corners = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0,
                                                  0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1};
    // Counter-clockwise seen from outside the unit cube.
    static const std::array<std::uint16_t, 36> indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    m_boxVertices = gl::createBuffer();
    glNamedBufferStorage(m_boxVertices.id(), sizeof corners, corners.data(), 0);
    m_boxIndices = gl::createBuffer();
    glNamedBufferStorage(m_boxIndices.id(), sizeof indices, indices.data(), 0);
    m_boxVao = gl::createVertexArray();
    glVertexArrayVertexBuffer(m_boxVao.id(), 0, m_boxVertices.id(), 0, 3 * sizeof(float));
    glVertexArrayElementBuffer(m_boxVao.id(), m_boxIndices.id());
    glEnableVertexArrayAttrib(m_boxVao.id(), 0);
    glVertexArrayAttribFormat(m_boxVao.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(m_boxVao.id(), 0, 0);
    m_emptyVao = gl::createVertexArray();
    const auto* vendor = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
    m_autoPath = vendor && std::string(vendor).find("NVIDIA") != std::string::npos ? RayMarchPath::Compute
                                                                                   : RayMarchPath::Fragment;
    m_proxyProgram = buildProgram("proxy.vert", "proxy.frag");
    m_proxyTextureToClip = requireUniform(m_proxyProgram.id(), "u_textureToClip", "proxy.vert + proxy.frag");
    // No define reaches the vertex stage: one compiled stage serves every fragment-path variant.
    m_fullscreenVertex = compileShader(GL_VERTEX_SHADER, "fullscreen.vert", {});
    m_entryExitFbo = gl::createFramebuffer();
    gl::checkGlError("creating the renderer");
}

VolumeRenderer::~VolumeRenderer() = default;

void VolumeRenderer::setData(const Volume& ct, const LabelMap* labels, const Limits& limits)
{
    if (ct.grid.voxelCount() == 0 || ct.values.size() != ct.grid.voxelCount())
        throw std::runtime_error("cannot render an empty volume");
    if (labels && !labels->grid.sameGridAs(ct.grid))
        throw std::runtime_error("the label map is not on the CT's grid");
    GLint max3d = 256, maxBufferTexels = 65536;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxBufferTexels);
    const glm::ivec3 full = ct.grid.dims;
    const std::uint64_t bytesPerVoxel = kCtBytesPerVoxel + kGradientBytesPerVoxel + (labels ? kLabelBytesPerVoxel : 0);
    int f = 1;
    const auto fits = [&](int factor) {
        const glm::ivec3 d = (full + factor - 1) / factor;
        const std::uint64_t voxels = std::uint64_t(d.x) * std::uint64_t(d.y) * std::uint64_t(d.z);
        // The smooth-boundary words are one buffer texel per voxel of the bricked grid.
        const std::uint64_t wordTexels = labels ? smoothBrickedVoxelCount(d) : 0;
        return d.x <= max3d && d.y <= max3d && d.z <= max3d &&
               wordTexels <= std::uint64_t(std::max<GLint>(maxBufferTexels, 0)) &&
               voxels * bytesPerVoxel + wordTexels * kSmoothBoundaryBytesPerVoxel <= limits.gpuBudgetBytes;
    };
    // Downsampled until it fits, or as far as it goes (one voxel: a budget below a brick of words).
    while (!fits(f) && glm::any(glm::greaterThan(full, glm::ivec3(f))))
        ++f;
    const glm::ivec3 dims = (full + f - 1) / f;
    std::vector<std::uint16_t> intensity(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
    std::vector<std::uint16_t> segments(labels ? intensity.size() : 0);
    parallelFor(0, dims.z, [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    const std::size_t out =
                        static_cast<std::size_t>(x) +
                        static_cast<std::size_t>(dims.x) * (y + static_cast<std::size_t>(dims.y) * z);
                    if (f == 1) {
                        intensity[out] = normalizedHu(ct.values[out]);
                        if (labels)
                            segments[out] = labels->segmentIndex[out];
                        continue;
                    }
                    double sum = 0.0;
                    int n = 0;
                    for (int dz = 0; dz < f; ++dz)
                        for (int dy = 0; dy < f; ++dy)
                            for (int dx = 0; dx < f; ++dx) {
                                const int i = x * f + dx, j = y * f + dy, k = z * f + dz;
                                if (i < full.x && j < full.y && k < full.z) {
                                    sum += ct.at(i, j, k);
                                    ++n;
                                }
                            }
                    intensity[out] = normalizedHu(static_cast<float>(sum / n));
                    if (labels)
                        segments[out] =
                            labels->at(std::min(x * f + f / 2, full.x - 1), std::min(y * f + f / 2, full.y - 1),
                                       std::min(z * f + f / 2, full.z - 1));
                }
    });
    while (glGetError() != GL_NO_ERROR) {
    }
    // One RGBA16 texel per voxel: the CT and its central differences (packCtTexels), read by one filtered fetch.
    m_intensity = gl::createLinearTexture3D(GL_RGBA16, dims.x, dims.y, dims.z);
    gl::checkGlError("allocating the CT texture");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); // rows of 2 bytes per voxel (the labels below), unpadded
    {
        const std::vector<std::int16_t> differences = packCentralDifferences(intensity, dims);
        constexpr int kSlab = 16; // planes packed and uploaded at a time, to keep the copy small
        std::vector<std::uint16_t> texels(static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * kSlab *
                                          4);
        for (int z0 = 0; z0 < dims.z; z0 += kSlab) {
            const int planes = std::min(kSlab, dims.z - z0);
            packCtTexels(intensity, differences, dims, z0, planes, texels);
            glTextureSubImage3D(m_intensity.id(), 0, 0, 0, z0, dims.x, dims.y, planes, GL_RGBA, GL_UNSIGNED_SHORT,
                                texels.data());
        }
    }
    gl::checkGlError("uploading the CT texture");
    m_occupancyGrid.build(intensity, labels ? &segments : nullptr, dims);
    m_segmented = labels != nullptr;
    m_labelShare.reset();
    m_labelShareBuffer.reset();
    m_labelVoxels.clear();
    if (labels) {
        m_labels = gl::createNearestTexture3D(GL_R16UI, dims.x, dims.y, dims.z);
        glTextureSubImage3D(m_labels.id(), 0, 0, 0, 0, dims.x, dims.y, dims.z, GL_RED_INTEGER, GL_UNSIGNED_SHORT,
                            segments.data());
        gl::checkGlError("uploading the label texture");
        m_smoothWords = smoothWordFormat(segments);
        m_labelVoxels = std::move(segments); // for the smooth-boundary shares, built on first use
    } else {
        m_labels.reset();
    }
    m_dims = dims;
    m_downsample = f;
    // Downsampled voxel I covers full voxels f*I .. f*I + f - 1, centred at f*I + (f - 1) / 2.
    const glm::dmat4 voxelToWorld = ct.grid.voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3((f - 1) * 0.5)) *
                                    glm::scale(glm::dmat4(1.0), glm::dvec3(f));
    m_textureToWorld = voxelToWorld * glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5)) *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(dims));
    m_minSpacingMm = ct.grid.minSpacingMm() * f;
    m_centreMm = glm::dvec3(m_textureToWorld * glm::dvec4(0.5, 0.5, 0.5, 1.0));
    m_radiusMm = halfLongestDiagonalMm(glm::dmat3(m_textureToWorld));
    m_tfRevision = ~std::uint64_t(0);
    m_tfStepMm = -1.0;
    m_tfTable = {}; // forces the TFs and the occupancy to be rebuilt for the new data
    m_occupancy.reset();
    m_blockImportance.reset();
    m_blockImportanceTfUploads = ~std::uint64_t(0);
}

void VolumeRenderer::ensureTargets(int width, int height, bool idMap)
{
    if (idMap && (width != m_idWidth || height != m_idHeight || !m_idFbo)) {
        m_idColor = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_idColor.id(), 1, GL_RGBA8, width, height);
        m_id = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_id.id(), 1, GL_RG32UI, width, height);
        m_idFbo = gl::createFramebuffer();
        glNamedFramebufferTexture(m_idFbo.id(), GL_COLOR_ATTACHMENT0, m_idColor.id(), 0);
        glNamedFramebufferTexture(m_idFbo.id(), GL_COLOR_ATTACHMENT1, m_id.id(), 0);
        const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glNamedFramebufferDrawBuffers(m_idFbo.id(), 2, buffers);
        try {
            gl::checkGlError("allocating the ID map");
        } catch (...) { // GL_OUT_OF_MEMORY: allocate again next frame, never use a half-made map
            m_idFbo.reset();
            throw;
        }
        m_idWidth = width;
        m_idHeight = height;
    }
    if (width == m_targetWidth && height == m_targetHeight && m_entry)
        return;
    for (gl::Texture* t : {&m_entry, &m_exit}) {
        *t = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(t->id(), 1, GL_RGBA32F, width, height);
        glTextureParameteri(t->id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t->id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    try {
        gl::checkGlError("allocating entry/exit textures");
    } catch (...) {
        m_entry.reset();
        m_exit.reset();
        throw;
    }
    m_targetWidth = width;
    m_targetHeight = height;
}

void VolumeRenderer::updateTf(const Scene& scene, double stepMm)
{
    TfTable table = buildTfTable(scene, stepMm);
    if (m_tf && m_tfSegments && table == m_tfTable)
        return;
    GLint maxLayers = 2048, maxBufferTexels = 65536;
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxBufferTexels);
    if (table.layers > maxLayers || table.segments.size() > static_cast<std::size_t>(maxBufferTexels))
        throw std::runtime_error("the transfer functions of " + std::to_string(table.segments.size()) +
                                 " segments need " + std::to_string(table.layers) +
                                 " layers; this OpenGL driver holds " + std::to_string(maxLayers) + " layers and " +
                                 std::to_string(maxBufferTexels) + " segments");
    while (glGetError() != GL_NO_ERROR) {
    }
    const std::string what = "uploading the transfer functions (" + std::to_string(table.rows) + " rows for " +
                             std::to_string(table.segments.size()) + " segments, " +
                             std::to_string(table.bytes() >> 10) + " KiB)";
    if (!m_tf || table.rowsPerLayer != m_tfRowsPerLayer || table.layers != m_tfLayers) {
        m_tfRowsPerLayer = 0; // until the new storage exists
        m_tf = gl::createTexture(GL_TEXTURE_2D_ARRAY);
        glTextureStorage3D(m_tf.id(), 1, GL_RGBA32F, kTfWidth, table.rowsPerLayer, table.layers);
        glTextureParameteri(m_tf.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(m_tf.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(m_tf.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(m_tf.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl::checkGlError(what);
        m_tfRowsPerLayer = table.rowsPerLayer;
        m_tfLayers = table.layers;
    }
    glTextureSubImage3D(m_tf.id(), 0, 0, 0, 0, kTfWidth, table.rowsPerLayer, table.layers, GL_RGBA, GL_FLOAT,
                        table.texels.data());
    const auto entryBytes = static_cast<GLsizeiptr>(table.segments.size() * sizeof(glm::vec4));
    if (!m_tfSegments || m_tfSegmentCount != table.segments.size()) {
        m_tfSegmentCount = 0;
        m_tfSegments.reset();
        m_tfSegmentBuffer = gl::createBuffer();
        glNamedBufferStorage(m_tfSegmentBuffer.id(), entryBytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
        m_tfSegments = gl::createTexture(GL_TEXTURE_BUFFER);
        glTextureBuffer(m_tfSegments.id(), GL_RGBA32F, m_tfSegmentBuffer.id());
        gl::checkGlError(what);
        m_tfSegmentCount = table.segments.size();
    }
    glNamedBufferSubData(m_tfSegmentBuffer.id(), 0, entryBytes, table.segments.data());
    // The occupancy follows the TFs and segment visibility, so it is redone exactly when they change.
    const std::vector<std::uint8_t> visible =
        m_occupancyGrid.visibleBlocks(table.texels, table.rows, kTfWidth, table.segmentRows());
    m_emptyBlockFraction = OccupancyGrid::emptyFraction(visible);
    const glm::ivec3 blocks = m_occupancyGrid.blockDims();
    const std::vector<std::uint8_t> reach = OccupancyGrid::emptyReach(visible, blocks);
    if (!m_occupancy)
        m_occupancy = gl::createNearestTexture3D(GL_R8UI, blocks.x, blocks.y, blocks.z);
    glTextureSubImage3D(m_occupancy.id(), 0, 0, 0, 0, blocks.x, blocks.y, blocks.z, GL_RED_INTEGER, GL_UNSIGNED_BYTE,
                        reach.data());
    gl::checkGlError(what);
    m_tfTable = std::move(table);
    ++m_tfUploads;
}

std::size_t VolumeRenderer::tfTextureBytes() const
{
    return m_tf && m_tfSegments ? m_tfTable.bytes() : 0;
}

VolumeRenderer::GpuMemory VolumeRenderer::gpuMemory() const
{
    GpuMemory m;
    m.voxels = std::uint64_t(m_dims.x) * std::uint64_t(m_dims.y) * std::uint64_t(m_dims.z);
    m.ctBytes = m_intensity ? kCtBytesPerVoxel * m.voxels : 0;
    m.gradientBytes = m_intensity ? kGradientBytesPerVoxel * m.voxels : 0; // the CT texture's x, y, z
    m.labelBytes = m_labels ? kLabelBytesPerVoxel * m.voxels : 0;
    m.smoothBoundaryBytes = m_labelShare ? kSmoothBoundaryBytesPerVoxel * smoothBrickedVoxelCount(m_dims) : 0;
    const glm::ivec3 blocks = m_occupancyGrid.blockDims();
    const std::uint64_t blockCount = std::uint64_t(blocks.x) * std::uint64_t(blocks.y) * std::uint64_t(blocks.z);
    m.blockBytes = (m_occupancy ? blockCount : 0) + (m_blockImportance ? 4 * blockCount : 0);
    const auto pixels = [](int w, int h) { return std::uint64_t(std::max(w, 0)) * std::uint64_t(std::max(h, 0)); };
    m.pixelBytes = (m_entry ? 2 * 16 * pixels(m_targetWidth, m_targetHeight) : 0) +
                   (m_idFbo ? (4 + 8) * pixels(m_idWidth, m_idHeight) : 0) +
                   (m_scaledColor ? 4 * pixels(m_scaledWidth, m_scaledHeight) : 0);
    m.tfBytes = tfTextureBytes();
    return m;
}

std::string toString(RayMarchPath path)
{
    switch (path) {
    case RayMarchPath::Auto:
        return "auto";
    case RayMarchPath::Fragment:
        return "fragment";
    case RayMarchPath::Compute:
        return "compute";
    }
    return "auto";
}

const RayCastProgram& VolumeRenderer::program(const ShaderVariant& variant, bool compute)
{
    const bool wideWords = variant.has(kSmoothBoundaries) && m_smoothWords == SmoothWordFormat::Wide;
    const std::uint64_t key =
        variant.flags | (compute ? std::uint64_t(1) << 32 : 0) | (wideWords ? std::uint64_t(1) << 33 : 0);
    auto it = m_programs.find(key);
    if (it == m_programs.end())
        it = m_programs.try_emplace(key, variant, compute, m_fullscreenVertex.id(), m_smoothWords).first;
    return it->second;
}

GLuint VolumeRenderer::labelShare()
{
    if (!m_labelShare) {
        const std::vector<std::uint32_t> packed =
            packSmoothLabels(m_labelVoxels, m_dims, SmoothWordOrder::Bricked, m_smoothWords);
        m_labelShareBuffer = gl::createBuffer();
        glNamedBufferStorage(m_labelShareBuffer.id(), static_cast<GLsizeiptr>(packed.size() * sizeof(std::uint32_t)),
                             packed.data(), 0);
        m_labelShare = gl::createTexture(GL_TEXTURE_BUFFER);
        glTextureBuffer(m_labelShare.id(), GL_RG32UI, m_labelShareBuffer.id());
        gl::checkGlError("uploading the smooth-boundary labels");
    }
    return m_labelShare.id();
}

void VolumeRenderer::updateBlockImportance(const Scene& scene, const ShaderVariant& variant)
{
    const ImportanceMeasureBound measure = importanceMeasureBound(
        scene, variant, gradientPerDifference(m_textureToWorld, m_dims, scene.settings.gradientFullScaleHuPerMm));
    if (m_blockImportance && measure == m_blockImportanceMeasure && m_blockImportanceTfUploads == m_tfUploads)
        return;
    const std::vector<float> bounds =
        m_occupancyGrid.importanceBounds(m_tfTable.texels, m_tfTable.rows, kTfWidth, measure, m_tfTable.segmentRows());
    const glm::ivec3 blocks = m_occupancyGrid.blockDims();
    if (!m_blockImportance)
        m_blockImportance = gl::createNearestTexture3D(GL_R32F, blocks.x, blocks.y, blocks.z);
    glTextureSubImage3D(m_blockImportance.id(), 0, 0, 0, 0, blocks.x, blocks.y, blocks.z, GL_RED, GL_FLOAT,
                        bounds.data());
    m_blockImportanceMeasure = measure;
    m_blockImportanceTfUploads = m_tfUploads;
    gl::checkGlError("uploading the block importance bounds");
}

void VolumeRenderer::updateSegmentImportance(const Scene& scene)
{
    // A buffer texture: a map may hold more segments than a 1D texture has texels (16384 on llvmpipe).
    std::vector<float> importance(std::max<std::size_t>(1, scene.segments.size()), 0.0f);
    const std::vector<double> effective = scene.effectiveImportances(); // hidden 0, selection raised
    for (std::size_t s = 0; s < effective.size(); ++s)
        importance[s] = static_cast<float>(effective[s]);
    const auto bytes = static_cast<GLsizeiptr>(importance.size() * sizeof(float));
    if (!m_segmentImportance || m_segmentImportanceCount != importance.size()) {
        m_segmentImportanceCount = 0;
        m_segmentImportance.reset();
        m_segmentImportanceBuffer = gl::createBuffer();
        glNamedBufferStorage(m_segmentImportanceBuffer.id(), bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
        m_segmentImportance = gl::createTexture(GL_TEXTURE_BUFFER);
        glTextureBuffer(m_segmentImportance.id(), GL_R32F, m_segmentImportanceBuffer.id());
        gl::checkGlError("allocating the segment importances");
        m_segmentImportanceCount = importance.size();
    }
    glNamedBufferSubData(m_segmentImportanceBuffer.id(), 0, bytes, importance.data());
}

IdMap VolumeRenderer::readIdMap() const
{
    IdMap map;
    if (!m_id)
        return map;
    map.width = m_idWidth;
    map.height = m_idHeight;
    std::vector<std::uint32_t> texels(static_cast<std::size_t>(m_idWidth) * m_idHeight * 2);
    glGetTextureImage(m_id.id(), 0, GL_RG_INTEGER, GL_UNSIGNED_INT, static_cast<GLsizei>(texels.size() * 4),
                      texels.data());
    map.segment.resize(texels.size() / 2);
    map.depthMm.resize(texels.size() / 2);
    const std::size_t width = static_cast<std::size_t>(m_idWidth);
    for (std::size_t glRow = 0; glRow < static_cast<std::size_t>(m_idHeight); ++glRow) {
        const std::size_t row = static_cast<std::size_t>(m_idHeight) - 1 - glRow; // GL's rows are bottom first
        for (std::size_t x = 0; x < width; ++x) {
            const std::size_t from = glRow * width + x, to = row * width + x;
            map.segment[to] = texels[2 * from];
            std::memcpy(&map.depthMm[to], &texels[2 * from + 1], 4);
        }
    }
    return map;
}

void VolumeRenderer::render(const Scene& scene, const RenderTarget& target, const RenderOptions& options)
{
    if (target.width <= 0 || target.height <= 0)
        return;
    const double scale = std::clamp(options.resolutionScale, 0.05, 1.0);
    if (scale >= 1.0 || !hasData()) {
        renderDirect(scene, target, options);
        return;
    }
    // Reduced resolution: render into our own framebuffer, then upscale into the target.
    const int w = std::max(1, static_cast<int>(std::lround(target.width * scale)));
    const int h = std::max(1, static_cast<int>(std::lround(target.height * scale)));
    const gl::StateGuard guard;
    if (w != m_scaledWidth || h != m_scaledHeight || !m_scaledFbo) {
        m_scaledColor = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(m_scaledColor.id(), 1, GL_RGBA8, w, h);
        m_scaledFbo = gl::createFramebuffer();
        glNamedFramebufferTexture(m_scaledFbo.id(), GL_COLOR_ATTACHMENT0, m_scaledColor.id(), 0);
        m_scaledWidth = w;
        m_scaledHeight = h;
    }
    renderDirect(scene, {m_scaledFbo.id(), w, h}, options);
    glBlitNamedFramebuffer(m_scaledFbo.id(), target.framebuffer, 0, 0, w, h, 0, 0, target.width, target.height,
                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
    gl::checkGlError("upscaling a reduced-resolution frame");
}

void VolumeRenderer::renderDirect(const Scene& scene, const RenderTarget& target, const RenderOptions& options)
{
    const gl::StateGuard guard;
    const glm::vec3 bg = scene.settings.background;
    if (!hasData()) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
        glViewport(0, 0, target.width, target.height);
        glClearColor(bg.r, bg.g, bg.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    const ShaderVariant variant = ShaderVariant::forScene(scene, m_segmented, options.idMap);
    const bool compute = options.path == RayMarchPath::Compute ||
                         (options.path == RayMarchPath::Auto && m_autoPath == RayMarchPath::Compute);
    m_lastPath = compute ? RayMarchPath::Compute : RayMarchPath::Fragment;
    // The compute path writes images: it always renders into our own colour + ID textures.
    ensureTargets(target.width, target.height, variant.has(kIdOutput) || compute);
    const double samplesPerVoxel = scene.settings.samplesPerVoxel * std::clamp(options.sampleScale, 0.01, 1.0);
    const double stepMm = m_minSpacingMm / std::max(samplesPerVoxel, 1e-3);
    updateTf(scene, stepMm);

    const double aspect = static_cast<double>(target.width) / target.height;
    const glm::dmat4 worldToClip = scene.camera.projectionMatrix(aspect, m_radiusMm) * scene.camera.viewMatrix();
    const glm::dmat4 textureToClip = worldToClip * m_textureToWorld;

    // Entry/exit pass: back faces into the exit texture, front faces into the entry texture. The
    // box's triangles wind counter-clockwise seen from outside in texture space; a left-handed
    // voxel-to-world matrix (negative determinant) mirrors them, so front and back swap.
    const bool mirrored = glm::determinant(glm::dmat3(m_textureToWorld)) < 0.0;
    const GLenum exitCulled = mirrored ? GL_BACK : GL_FRONT;
    const GLenum entryCulled = mirrored ? GL_FRONT : GL_BACK;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_entryExitFbo.id());
    glViewport(0, 0, target.width, target.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST); // a host painting with QPainter may leave it on
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_CULL_FACE);
    glUseProgram(m_proxyProgram.id());
    glProgramUniformMatrix4fv(m_proxyProgram.id(), m_proxyTextureToClip, 1, GL_FALSE,
                              glm::value_ptr(toFloat(textureToClip)));
    glBindVertexArray(m_boxVao.id());
    const float clearZero[4] = {0, 0, 0, 0};
    for (const auto& [texture, culled] : {std::pair{m_exit.id(), exitCulled}, std::pair{m_entry.id(), entryCulled}}) {
        glNamedFramebufferTexture(m_entryExitFbo.id(), GL_COLOR_ATTACHMENT0, texture, 0);
        glClearNamedFramebufferfv(m_entryExitFbo.id(), GL_COLOR, 0, clearZero);
        glCullFace(culled);
        glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_SHORT, nullptr);
    }
    glDisable(GL_CULL_FACE);

    // Ray-casting pass, over the tile only when one is given.
    glm::ivec4 tile(0, 0, target.width, target.height);
    if (options.tilePx.z > 0 && options.tilePx.w > 0) {
        const glm::ivec2 low =
            glm::clamp(glm::ivec2(options.tilePx), glm::ivec2(0), glm::ivec2(target.width, target.height));
        const glm::ivec2 high = glm::clamp(glm::ivec2(options.tilePx) + glm::ivec2(options.tilePx.z, options.tilePx.w),
                                           low, glm::ivec2(target.width, target.height));
        tile = glm::ivec4(low, high - low);
    }
    if (tile.z <= 0 || tile.w <= 0)
        return;
    const RayCastProgram& prog = program(variant, compute);
    m_lastVariant = variant;
    const bool toIdFbo = variant.has(kIdOutput) || compute;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, toIdFbo ? m_idFbo.id() : target.framebuffer);
    glViewport(0, 0, target.width, target.height);
    glUseProgram(prog.id());
    {
        // One helper per effect of the variant; the bindings unbind every unit they bound at the
        // end of this block.
        RayCastBindings bind(prog);
        const RenderSettings& rs = scene.settings;
        const glm::dmat3 texToWorldDir(m_textureToWorld);
        bind.ray({toFloat(glm::inverse(textureToClip)), glm::mat3(texToWorldDir), m_dims, static_cast<float>(stepMm)},
                 rs, m_entry.id(), m_exit.id(), m_intensity.id());
        bind.classification(m_tf.id(), m_tfRowsPerLayer, m_tfSegments.id());
        bind.cuts(cutFrame(scene, m_textureToWorld));
        if (variant.has(kSmoothBoundaries))
            bind.smoothBoundaries(labelShare());
        else if (variant.has(kSegmented))
            bind.nearestLabels(m_labels.id());
        if (variant.needsGradient())
            bind.gradient(glm::mat3(glm::transpose(glm::inverse(texToWorldDir))), rs);
        if (variant.has(kShadingBlinnPhong) || variant.has(kShadingTone))
            bind.shading(rs);
        if (variant.has(kMeasureSilhouette) || variant.has(kSilhouetteDarkening))
            bind.silhouette(rs);
        if (variant.has(kSilhouetteDarkening))
            bind.darkening(rs);
        if (variant.has(kImportance))
            bind.importance(rs, importanceBound(scene, variant), importanceExitSlack(rs));
        if (variant.has(kMeasureSegment)) {
            updateSegmentImportance(scene);
            bind.segmentMeasure(m_segmentImportance.id());
        }
        if (variant.has(kLens)) {
            const double lensUnit = std::min(target.width, target.height);
            bind.lens({static_cast<float>(scene.lens.centre.x * target.width),
                       static_cast<float>(scene.lens.centre.y * target.height),
                       static_cast<float>(scene.lens.radius * lensUnit),
                       static_cast<float>(scene.lens.softWidth * lensUnit)});
        }
        if (variant.has(kEmptySpaceSkipping)) {
            if (variant.has(kImportance))
                updateBlockImportance(scene, variant);
            bind.emptySpaceSkipping(m_occupancy.id(), variant.has(kImportance) ? m_blockImportance.id() : 0);
        }
        if (compute)
            bind.computeTargets(tile, m_idColor.id(), m_id.id());
        bind.checkComplete();
        if (compute) {
            glDispatchCompute(static_cast<GLuint>((tile.z + 7) / 8), static_cast<GLuint>((tile.w + 7) / 8), 1);
            glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
        } else {
            glEnable(GL_SCISSOR_TEST);
            glScissor(tile.x, tile.y, tile.z, tile.w);
            glBindVertexArray(m_emptyVao.id());
            glDrawArrays(GL_TRIANGLES, 0, 3);
            glDisable(GL_SCISSOR_TEST);
        }
        m_lastTextureUnits = bind.textureUnits();
    }
    if (toIdFbo)
        glBlitNamedFramebuffer(m_idFbo.id(), target.framebuffer, tile.x, tile.y, tile.x + tile.z, tile.y + tile.w,
                               tile.x, tile.y, tile.x + tile.z, tile.y + tile.w, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl::checkGlError("ray casting");
}

} // namespace ves
