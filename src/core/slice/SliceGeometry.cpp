#include "core/slice/SliceGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ves {

namespace {

// In-plane directions per orientation (radiological convention, see the header) and the normal.
struct Frame {
    glm::dvec3 column, row, normal;
};

Frame frameOf(SliceOrientation orientation)
{
    switch (orientation) {
    case SliceOrientation::Axial:
        return {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
    case SliceOrientation::Coronal:
        return {{-1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    case SliceOrientation::Sagittal:
        return {{0, -1, 0}, {0, 0, -1}, {1, 0, 0}};
    }
    return {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
}

// The world axis a unit axis direction runs along (0..2).
int axisOf(const glm::dvec3& direction)
{
    return std::abs(direction.x) > 0.5 ? 0 : std::abs(direction.y) > 0.5 ? 1 : 2;
}

// The patient direction a world axis direction points to (RAS: +x right, +y anterior, +z superior).
char letterOf(const glm::dvec3& direction)
{
    static constexpr char kPositive[] = {'R', 'A', 'S'}, kNegative[] = {'L', 'P', 'I'};
    const int axis = axisOf(direction);
    return direction[axis] > 0 ? kPositive[axis] : kNegative[axis];
}

} // namespace

std::string toString(SliceOrientation orientation)
{
    switch (orientation) {
    case SliceOrientation::Axial:
        return "axial";
    case SliceOrientation::Coronal:
        return "coronal";
    case SliceOrientation::Sagittal:
        return "sagittal";
    }
    return "axial";
}

std::optional<SliceOrientation> sliceOrientationFromString(const std::string& name)
{
    for (const SliceOrientation o : {SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal})
        if (toString(o) == name)
            return o;
    return std::nullopt;
}

int normalWorldAxis(SliceOrientation orientation)
{
    return axisOf(frameOf(orientation).normal);
}

double spacingAlongWorldAxisMm(const VolumeGrid& grid, int axis)
{
    double best = -1.0, spacing = 0.0;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 step(grid.voxelToWorld[k]);
        const double length = glm::length(step);
        if (length <= 0.0)
            continue;
        const double alignment = std::abs(step[axis]) / length;
        if (alignment > best) {
            best = alignment;
            spacing = std::abs(step[axis]);
        }
    }
    return spacing > 0.0 ? spacing : 1.0;
}

SliceGeometry::SliceGeometry(const VolumeGrid& grid, SliceOrientation orientation, double positionMm,
                             std::optional<double> pixelSizeMm)
{
    if (glm::any(glm::lessThan(grid.dims, glm::ivec3(1))))
        throw std::invalid_argument("SliceGeometry: the volume has no voxels (" + grid.describe() + ")");
    if (pixelSizeMm && !(*pixelSizeMm > 0.0 && std::isfinite(*pixelSizeMm)))
        throw std::invalid_argument("SliceGeometry: the pixel size must be a positive number of mm");
    const Frame frame = frameOf(orientation);
    m_orientation = orientation;
    m_columnDirection = frame.column;
    m_rowDirection = frame.row;
    m_normal = frame.normal;

    // The box of all voxels (corners half a voxel beyond the outer centres) in the plane, and the
    // range of voxel centres along the normal.
    glm::dvec2 low(std::numeric_limits<double>::max()), high(std::numeric_limits<double>::lowest());
    double firstMm = std::numeric_limits<double>::max(), lastMm = std::numeric_limits<double>::lowest();
    const glm::dvec3 lastIndex = glm::dvec3(grid.dims) - 1.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 pick((corner & 1) ? 1.0 : 0.0, (corner & 2) ? 1.0 : 0.0, (corner & 4) ? 1.0 : 0.0);
        const glm::dvec3 boxCorner = grid.worldOf(pick * (lastIndex + 1.0) - 0.5);
        const glm::dvec2 inPlane(glm::dot(boxCorner, m_columnDirection), glm::dot(boxCorner, m_rowDirection));
        low = glm::min(low, inPlane);
        high = glm::max(high, inPlane);
        const double along = glm::dot(grid.worldOf(pick * lastIndex), m_normal);
        firstMm = std::min(firstMm, along);
        lastMm = std::max(lastMm, along);
    }
    const glm::dvec2 centre = 0.5 * (low + high);
    m_boxCentreMm = centre.x * m_columnDirection + centre.y * m_rowDirection;
    m_boxSizeMm = high - low;
    m_firstPositionMm = firstMm;
    m_lastPositionMm = lastMm;
    m_stepMm = spacingAlongWorldAxisMm(grid, axisOf(m_normal));
    m_positionMm = clampPositionMm(positionMm);

    const double pixelMm = pixelSizeMm ? *pixelSizeMm
                                       : std::min(spacingAlongWorldAxisMm(grid, axisOf(m_columnDirection)),
                                                  spacingAlongWorldAxisMm(grid, axisOf(m_rowDirection)));
    // The natural size covers the box; the tolerance keeps an exact fit from gaining a pixel.
    const auto pixelsFor = [pixelMm](double sizeMm) {
        return std::max(1, static_cast<int>(std::ceil(sizeMm / pixelMm - 1e-6)));
    };
    placeImage(pixelsFor(m_boxSizeMm.x), pixelsFor(m_boxSizeMm.y), pixelMm);
}

SliceGeometry SliceGeometry::atCentre(const VolumeGrid& grid, SliceOrientation orientation,
                                      std::optional<double> pixelSizeMm)
{
    SliceGeometry g(grid, orientation, 0.0, pixelSizeMm);
    return g.atPositionMm(0.5 * (g.m_firstPositionMm + g.m_lastPositionMm));
}

void SliceGeometry::placeImage(int widthPx, int heightPx, double pixelSizeMm, const glm::dvec2& panMm)
{
    m_widthPx = widthPx;
    m_heightPx = heightPx;
    m_pixelSizeMm = pixelSizeMm;
    m_topLeftMm = m_boxCentreMm + (panMm.x - 0.5 * widthPx * pixelSizeMm) * m_columnDirection +
                  (panMm.y - 0.5 * heightPx * pixelSizeMm) * m_rowDirection;
}

SliceGeometry SliceGeometry::fittedTo(int widthPx, int heightPx) const
{
    if (widthPx < 1 || heightPx < 1)
        throw std::invalid_argument("SliceGeometry::fittedTo: the image needs at least one pixel");
    SliceGeometry g = *this;
    const double pixelMm = std::max(m_boxSizeMm.x / widthPx, m_boxSizeMm.y / heightPx);
    g.placeImage(widthPx, heightPx, pixelMm > 0.0 ? pixelMm : m_pixelSizeMm);
    return g;
}

SliceGeometry SliceGeometry::viewed(int widthPx, int heightPx, double zoom, const glm::dvec2& panMm) const
{
    if (!(zoom > 0.0) || !std::isfinite(zoom) || !std::isfinite(panMm.x) || !std::isfinite(panMm.y))
        throw std::invalid_argument("SliceGeometry::viewed: the zoom must be a positive number and the pan finite");
    SliceGeometry g = fittedTo(widthPx, heightPx);
    g.placeImage(widthPx, heightPx, g.m_pixelSizeMm / zoom, panMm);
    return g;
}

SliceGeometry SliceGeometry::atPositionMm(double positionMm) const
{
    SliceGeometry g = *this;
    g.m_positionMm = clampPositionMm(positionMm);
    return g;
}

SliceGeometry SliceGeometry::steppedBy(int slices) const
{
    return atPositionMm(m_positionMm + slices * m_stepMm);
}

glm::dvec3 SliceGeometry::pixelToWorldMm(const glm::dvec2& pixel) const
{
    return m_topLeftMm + (pixel.x * m_pixelSizeMm) * m_columnDirection + (pixel.y * m_pixelSizeMm) * m_rowDirection +
           m_positionMm * m_normal;
}

glm::dvec3 SliceGeometry::pixelCentreToWorldMm(int column, int row) const
{
    return pixelToWorldMm({column + 0.5, row + 0.5});
}

glm::dvec2 SliceGeometry::worldToPixel(const glm::dvec3& worldMm) const
{
    const glm::dvec3 d = worldMm - m_topLeftMm;
    return {glm::dot(d, m_columnDirection) / m_pixelSizeMm, glm::dot(d, m_rowDirection) / m_pixelSizeMm};
}

double SliceGeometry::distanceFromPlaneMm(const glm::dvec3& worldMm) const
{
    return glm::dot(worldMm, m_normal) - m_positionMm;
}

int SliceGeometry::sliceCount() const
{
    return static_cast<int>(std::floor((m_lastPositionMm - m_firstPositionMm) / m_stepMm + 1e-6)) + 1;
}

int SliceGeometry::sliceIndex() const
{
    const int index = static_cast<int>(std::lround((m_positionMm - m_firstPositionMm) / m_stepMm));
    return std::clamp(index, 0, sliceCount() - 1);
}

double SliceGeometry::positionOfSliceMm(int index) const
{
    return clampPositionMm(m_firstPositionMm + std::clamp(index, 0, sliceCount() - 1) * m_stepMm);
}

double SliceGeometry::clampPositionMm(double positionMm) const
{
    if (!std::isfinite(positionMm))
        return 0.5 * (m_firstPositionMm + m_lastPositionMm);
    return std::clamp(positionMm, m_firstPositionMm, m_lastPositionMm);
}

SliceEdgeLetters SliceGeometry::edgeLetters() const
{
    return {letterOf(-m_columnDirection), letterOf(m_columnDirection), letterOf(-m_rowDirection),
            letterOf(m_rowDirection)};
}

std::array<glm::dvec3, 4> SliceGeometry::boxCornersMm() const
{
    const glm::dvec3 centre = m_boxCentreMm + m_positionMm * m_normal;
    const glm::dvec3 halfColumn = 0.5 * m_boxSizeMm.x * m_columnDirection;
    const glm::dvec3 halfRow = 0.5 * m_boxSizeMm.y * m_rowDirection;
    return {centre - halfColumn - halfRow, centre + halfColumn - halfRow, centre + halfColumn + halfRow,
            centre - halfColumn + halfRow};
}

} // namespace ves
