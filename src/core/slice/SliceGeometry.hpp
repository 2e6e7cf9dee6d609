#pragma once
// The 2D frame of a cross-section through a volume: which world plane it shows, where its pixels
// lie in world millimetres (RAS: +x toward the patient's right, +y anterior, +z superior), and the
// slice positions one can step through. Pure geometry: no pixels, no GL, no Qt.
//
// Images follow the radiological convention, the patient seen from the feet (axial) or from the
// front (coronal), so that the patient's right is on the viewer's left:
//   axial     image +x = world -x (patient's right on the left),   image +y (down) = world -y (anterior up)
//   coronal   image +x = world -x (patient's right on the left),   image +y (down) = world -z (superior up)
//   sagittal  image +x = world -y (anterior on the left),          image +y (down) = world -z (superior up)
// The plane is always perpendicular to a world axis (not to a voxel axis): on an oblique or sheared
// grid the slice cuts the voxels obliquely and is resampled.
#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "core/model/Volume.hpp"

namespace ves {

enum class SliceOrientation { Axial, Coronal, Sagittal };
std::string toString(SliceOrientation orientation); // "axial", "coronal", "sagittal"
std::optional<SliceOrientation> sliceOrientationFromString(const std::string& name);

// The world axis (0 = x, 1 = y, 2 = z) a slice of this orientation is perpendicular to.
int normalWorldAxis(SliceOrientation orientation);

// Patient directions at the four edges of a slice image: 'R', 'L', 'A', 'P', 'S' or 'I'.
struct SliceEdgeLetters {
    char left = '?', right = '?', top = '?', bottom = '?';
};

// Pixel coordinates are continuous: pixel (column c, row r) covers [c, c + 1) x [r, r + 1), its
// centre is (c + 0.5, r + 0.5); row 0 is the top of the image. Immutable: the "with" functions
// return a changed copy.
class SliceGeometry {
public:
    // The slice of `grid` at `positionMm` along the world normal (clamped to the volume's range),
    // at its natural size: `pixelSizeMm` (> 0; when absent, the finer of the volume's spacings
    // along the two in-plane world axes) over the volume's bounding box (the boxes of all voxels)
    // in the plane, the image centred on the box.
    SliceGeometry(const VolumeGrid& grid, SliceOrientation orientation, double positionMm,
                  std::optional<double> pixelSizeMm = std::nullopt);
    // The slice at the centre of the volume's range of positions.
    static SliceGeometry atCentre(const VolumeGrid& grid, SliceOrientation orientation,
                                  std::optional<double> pixelSizeMm = std::nullopt);

    // The same slice shown in an image of `widthPx` x `heightPx` (each >= 1), the bounding box
    // fitted into it whole (square pixels, the image centred on the box).
    SliceGeometry fittedTo(int widthPx, int heightPx) const;
    // The slice as a viewer shows it in `widthPx` x `heightPx`: fitted (fittedTo), magnified
    // `zoom` times (> 0; 2 = twice as large), and the image centre moved `panMm` (mm along
    // columnDirection() and rowDirection()) away from the centre of the box.
    SliceGeometry viewed(int widthPx, int heightPx, double zoom, const glm::dvec2& panMm) const;
    // The same frame at another position (clamped), or `slices` steps of stepMm() away (clamped).
    SliceGeometry atPositionMm(double positionMm) const;
    SliceGeometry steppedBy(int slices) const;

    SliceOrientation orientation() const { return m_orientation; }
    int widthPx() const { return m_widthPx; }
    int heightPx() const { return m_heightPx; }
    double pixelSizeMm() const { return m_pixelSizeMm; }
    // Position of the plane along the world normal, mm (RAS z for axial, y for coronal, x for sagittal).
    double positionMm() const { return m_positionMm; }

    // Unit world directions of image +x (columns), image +y (rows, downward) and the normal axis
    // (the +world axis of the position, not necessarily columns x rows).
    glm::dvec3 columnDirection() const { return m_columnDirection; }
    glm::dvec3 rowDirection() const { return m_rowDirection; }
    glm::dvec3 normal() const { return m_normal; }

    // World mm of a point in continuous pixel coordinates, on the plane.
    glm::dvec3 pixelToWorldMm(const glm::dvec2& pixel) const;
    // World mm of the centre of pixel (column, row).
    glm::dvec3 pixelCentreToWorldMm(int column, int row) const;
    // Continuous pixel coordinates of a world point projected onto the plane (along the normal).
    glm::dvec2 worldToPixel(const glm::dvec3& worldMm) const;
    // Signed distance in mm of a world point from the plane along normal().
    double distanceFromPlaneMm(const glm::dvec3& worldMm) const;

    // Stepping: one slice is one voxel along the normal (the volume's spacing along that world
    // axis). Positions run from firstPositionMm() (the lowest voxel centre along the normal) to
    // lastPositionMm() (the highest); sliceCount() positions one step apart fit in between.
    double stepMm() const { return m_stepMm; }
    double firstPositionMm() const { return m_firstPositionMm; }
    double lastPositionMm() const { return m_lastPositionMm; }
    int sliceCount() const;
    // Index of the slice nearest to positionMm() (0 .. sliceCount() - 1), and the position of one.
    int sliceIndex() const;
    double positionOfSliceMm(int index) const;
    double clampPositionMm(double positionMm) const;

    SliceEdgeLetters edgeLetters() const;
    // World corners (mm, on the plane) of the volume's bounding box in the plane, as the image
    // shows them: top left, top right, bottom right, bottom left. The outline of the slice.
    std::array<glm::dvec3, 4> boxCornersMm() const;

private:
    SliceGeometry() = default;
    // The image centre lies `panMm` (along columns and rows) from the box centre.
    void placeImage(int widthPx, int heightPx, double pixelSizeMm, const glm::dvec2& panMm = glm::dvec2(0.0));

    SliceOrientation m_orientation = SliceOrientation::Axial;
    glm::dvec3 m_columnDirection{0.0}, m_rowDirection{0.0}, m_normal{0.0};
    // Bounding box of the volume in the image plane: its centre (world mm, on no particular plane)
    // and its size along columns and rows, mm.
    glm::dvec3 m_boxCentreMm{0.0};
    glm::dvec2 m_boxSizeMm{0.0};
    glm::dvec3 m_topLeftMm{0.0}; // world of pixel coordinates (0, 0) with the normal component 0
    double m_pixelSizeMm = 1.0;
    int m_widthPx = 1, m_heightPx = 1;
    double m_positionMm = 0.0, m_firstPositionMm = 0.0, m_lastPositionMm = 0.0, m_stepMm = 1.0;
};

// The volume's spacing along world axis `axis` (0..2): the component along that axis of one step
// of the voxel axis that runs most nearly along it (on an axis-aligned grid, that axis' spacing;
// on a gantry-tilted one, the distance between the slices along the axis).
double spacingAlongWorldAxisMm(const VolumeGrid& grid, int axis);

} // namespace ves
