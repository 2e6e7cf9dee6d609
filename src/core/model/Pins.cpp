#include "core/model/Pins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ves {

namespace {

struct WorldRay {
    glm::dvec3 origin{0.0};    // on the near plane
    glm::dvec3 direction{0.0}; // unit
};

WorldRay rayThrough(const glm::dmat4& clipToWorld, glm::dvec2 ndc)
{
    const glm::dvec4 n = clipToWorld * glm::dvec4(ndc, -1.0, 1.0);
    const glm::dvec4 f = clipToWorld * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 nearPoint = glm::dvec3(n) / n.w, farPoint = glm::dvec3(f) / f.w;
    return {nearPoint, glm::normalize(farPoint - nearPoint)};
}

// Where the ray enters the grid's box (the voxels' outer corners), in mm from its origin and at
// least 0 (an origin inside the box is the entry, as the near plane is for the renderer).
std::optional<double> boxEntryMm(const VolumeGrid& grid, const WorldRay& ray)
{
    const glm::dmat4 worldToVoxel = glm::inverse(grid.voxelToWorld);
    const glm::dvec3 o = glm::dvec3(worldToVoxel * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d = glm::dvec3(worldToVoxel * glm::dvec4(ray.direction, 0.0)); // per mm
    double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const double lo = -0.5, hi = grid.dims[a] - 0.5;
        if (d[a] == 0.0) {
            if (o[a] < lo || o[a] > hi)
                return std::nullopt;
            continue;
        }
        const double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
    }
    if (t0 > t1 || t1 < 0.0)
        return std::nullopt;
    return std::max(t0, 0.0);
}

glm::dmat4 worldToClipOf(const Camera& camera, double aspect, const VolumeGrid& grid)
{
    return camera.projectionMatrix(aspect, sceneRadiusMm(grid)) * camera.viewMatrix();
}

// The number of bytes of the first `chars` UTF-8 characters of `s` (all of it when shorter).
std::size_t utf8Prefix(const std::string& s, std::size_t chars)
{
    std::size_t i = 0, n = 0;
    while (i < s.size() && n < chars) {
        ++i;
        while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80)
            ++i; // continuation bytes belong to the character before
        ++n;
    }
    return i;
}

} // namespace

std::string pinCaption(std::size_t index, const std::string& note)
{
    std::string text;
    for (const char c : note)
        text += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
    const std::size_t first = text.find_first_not_of(' ');
    text = first == std::string::npos ? std::string() : text.substr(first, text.find_last_not_of(' ') - first + 1);
    const std::string number = std::to_string(index + 1);
    if (text.empty())
        return number;
    const std::size_t cut = utf8Prefix(text, kPinCaptionNoteChars);
    if (cut < text.size())
        text = text.substr(0, cut) + "...";
    return number + ": " + text;
}

double sceneRadiusMm(const VolumeGrid& grid)
{
    // The renderer's texture box: the voxel axes times the dims (VolumeRenderer's m_radiusMm).
    glm::dmat3 axes(grid.voxelToWorld);
    for (int a = 0; a < 3; ++a)
        axes[a] *= static_cast<double>(grid.dims[a]);
    return halfLongestDiagonalMm(axes);
}

std::optional<glm::dvec3> pointAtDepth(const Camera& camera, double aspect, const VolumeGrid& grid, glm::dvec2 ndc,
                                       double depthMm)
{
    if (!(depthMm >= 0.0) || !std::isfinite(depthMm))
        return std::nullopt;
    const WorldRay ray = rayThrough(glm::inverse(worldToClipOf(camera, aspect, grid)), ndc);
    const std::optional<double> entry = boxEntryMm(grid, ray);
    if (!entry)
        return std::nullopt;
    return ray.origin + ray.direction * (*entry + depthMm);
}

std::optional<glm::dvec3> pointAtPixel(const Camera& camera, const VolumeGrid& grid, int width, int height, int x,
                                       int yDown, double depthMm)
{
    if (width <= 0 || height <= 0)
        return std::nullopt;
    const glm::dvec2 ndc(2.0 * (x + 0.5) / width - 1.0, 1.0 - 2.0 * (yDown + 0.5) / height);
    return pointAtDepth(camera, static_cast<double>(width) / height, grid, ndc, depthMm);
}

std::optional<ScreenPoint> projectToScreen(const Camera& camera, double aspect, const VolumeGrid& grid,
                                           const glm::dvec3& pointMm)
{
    const glm::dmat4 worldToClip = worldToClipOf(camera, aspect, grid);
    const glm::dvec4 clip = worldToClip * glm::dvec4(pointMm, 1.0);
    if (!(clip.w > 0.0))
        return std::nullopt;
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    if (std::abs(ndc.x) > 1.0 || std::abs(ndc.y) > 1.0)
        return std::nullopt;
    const WorldRay ray = rayThrough(glm::inverse(worldToClip), ndc);
    const std::optional<double> entry = boxEntryMm(grid, ray);
    if (!entry)
        return std::nullopt;
    return ScreenPoint{ndc, glm::dot(pointMm - ray.origin, ray.direction) - *entry};
}

bool pinSeen(double pinDepthMm, double mapDepthMm, double toleranceMm)
{
    return mapDepthMm < 0.0 || mapDepthMm >= pinDepthMm - toleranceMm;
}

} // namespace ves
