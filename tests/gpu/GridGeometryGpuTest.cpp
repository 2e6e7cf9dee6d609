// One object on many grids: the picture must not depend on how a volume is
// stored (right- or left-handed voxel axes, in every file format) nor on its scale (voxels from
// 1e-4 mm to 1e4 mm). The oracle is the same object rendered from the plain right-handed 3 mm grid:
// nothing here shares a code path with the case it checks except the renderer under test.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../unit/TestUtil.hpp"
#include "GpuTestSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/io/VolumeIO.hpp"
#include "core/raycast/ImageMetrics.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;
using ves::test::TempDir;

namespace {

constexpr int kDims = 20;
constexpr int kImagePx = 48;

// Two overlapping balls on the grid's diagonal (segments 1 and 2 in air), so that every standard
// view sees one partly in front of the other: compositing them in the wrong order shows.
struct Object {
    Volume ct;
    LabelMap labels;
};

Object makeObject(const glm::dmat4& voxelToWorld, bool flipX)
{
    Object o;
    o.ct.grid.dims = glm::ivec3(kDims);
    o.ct.grid.voxelToWorld = voxelToWorld;
    if (flipX) { // the same world positions with the first voxel axis reversed (determinant < 0)
        o.ct.grid.voxelToWorld[3] += voxelToWorld[0] * double(kDims - 1);
        o.ct.grid.voxelToWorld[0] = -voxelToWorld[0];
    }
    o.ct.values.assign(o.ct.grid.voxelCount(), -1000.0f);
    std::vector<std::int64_t> raw(o.ct.grid.voxelCount(), 0);
    const glm::dvec3 centres[2] = {glm::dvec3(7.0, 7.5, 8.0), glm::dvec3(12.0, 12.5, 11.5)};
    for (int k = 0; k < kDims; ++k)
        for (int j = 0; j < kDims; ++j)
            for (int i = 0; i < kDims; ++i) {
                const glm::dvec3 p(flipX ? kDims - 1 - i : i, j, k); // index on the right-handed grid
                for (int s = 0; s < 2; ++s)
                    if (glm::length(p - centres[s]) <= 5.5) {
                        o.ct.values[o.ct.index(i, j, k)] = s == 0 ? 60.0f : 250.0f;
                        raw[o.ct.index(i, j, k)] = s + 1;
                    }
            }
    o.labels = makeLabelMap(o.ct.grid, ScalarType::UInt8, raw, "object");
    return o;
}

glm::dmat4 scaledGrid(double voxelMm)
{
    glm::dmat4 m(voxelMm);
    m[3] = glm::dvec4(glm::dvec3(-0.5 * kDims * voxelMm) + glm::dvec3(3.0, -2.0, 1.0) * voxelMm, 1.0);
    return m;
}

// Renders the object as a student sees it by default, except jitter (off, for a deterministic
// image); `opacityPerMm` per segment, scaled by the caller to the voxel size where it matters.
std::vector<std::uint8_t> render(const Volume& ct, const LabelMap& labels, StandardView view, double opacityPerMm)
{
    Anatomy anatomy;
    Scene scene = Scene::forData(&labels, anatomy);
    scene.settings.jitter = false;
    for (std::size_t s = 1; s < scene.segments.size(); ++s) {
        scene.segments[s].opacityPerMm = opacityPerMm;
        scene.segments[s].color = s == 1 ? glm::vec3(0.9f, 0.3f, 0.2f) : glm::vec3(0.2f, 0.5f, 0.9f);
    }
    scene.camera = viewCamera(ct.grid, view);
    VolumeRenderer renderer;
    renderer.setData(ct, &labels);
    OffscreenTarget target(kImagePx, kImagePx);
    renderer.render(scene, target.target());
    return target.readPixels();
}

// MetaImage and NRRD headers written here, from the definitions of the formats (MetaImage is in
// LPS, NRRD states its space), not by our writers: the readers are checked against the formats.
template <typename T> void writeRaw(const std::filesystem::path& path, const std::vector<T>& values)
{
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
}

std::string vectorText(const glm::dvec3& v, const char* open, const char* separator, const char* close)
{
    std::ostringstream s;
    s.precision(17);
    s << open << v.x << separator << v.y << separator << v.z << close;
    return s.str();
}

template <typename T>
void writeHeaderAndRaw(const VolumeGrid& grid, const std::vector<T>& values, const std::filesystem::path& path,
                       const char* metaType, const char* nrrdType)
{
    const glm::dmat4& m = grid.voxelToWorld;
    const glm::dvec3 lps(-1.0, -1.0, 1.0);
    std::ostringstream h;
    h.precision(17);
    const std::string rawName = path.stem().string() + ".raw";
    if (path.extension() == ".mhd") {
        const glm::dvec3 spacing = grid.spacingMm();
        h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
          << "DimSize = " << grid.dims.x << " " << grid.dims.y << " " << grid.dims.z << "\n"
          << "ElementSpacing = " << vectorText(spacing, "", " ", "") << "\nTransformMatrix =";
        for (int axis = 0; axis < 3; ++axis)
            h << vectorText(lps * glm::dvec3(m[axis]) / spacing[axis], " ", " ", "");
        h << "\nOffset = " << vectorText(lps * glm::dvec3(m[3]), "", " ", "") << "\nElementType = " << metaType
          << "\nElementDataFile = " << rawName << "\n";
    } else {
        h << "NRRD0004\ntype: " << nrrdType << "\ndimension: 3\nspace: right-anterior-superior\nsizes: " << grid.dims.x
          << " " << grid.dims.y << " " << grid.dims.z << "\nspace directions:";
        for (int axis = 0; axis < 3; ++axis)
            h << vectorText(glm::dvec3(m[axis]), " (", ",", ")");
        h << "\nspace origin: " << vectorText(glm::dvec3(m[3]), "(", ",", ")")
          << "\nendian: little\nencoding: raw\ndata file: " << rawName << "\n";
    }
    ves::test::writeText(path, h.str());
    writeRaw(path.parent_path() / rawName, values);
}

// Writes CT and labels in the format of `extension`.
void writeObject(const Object& o, const std::filesystem::path& ctPath, const std::filesystem::path& labelsPath)
{
    const std::string extension = ctPath.extension().string();
    if (extension != ".mhd" && extension != ".nhdr") {
        writeVolume(o.ct, ctPath);
        writeLabelMap(o.labels, labelsPath);
        return;
    }
    std::vector<std::uint8_t> labelValues(o.labels.segmentIndex.size());
    for (std::size_t i = 0; i < labelValues.size(); ++i)
        labelValues[i] = static_cast<std::uint8_t>(o.labels.labelValues[o.labels.segmentIndex[i]]);
    writeHeaderAndRaw(o.ct.grid, o.ct.values, ctPath, "MET_FLOAT", "float");
    writeHeaderAndRaw(o.labels.grid, labelValues, labelsPath, "MET_UCHAR", "uchar");
}

Object loadObject(const std::filesystem::path& ctPath, const std::filesystem::path& labelsPath)
{
    DatasetSpec spec;
    spec.ct = ctPath;
    spec.labels = labelsPath;
    Diagnostics d;
    Dataset data = loadDataset(spec, d);
    return {std::move(data.ct), std::move(*data.labels)};
}

int maxChannelDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (i % 4 != 3)
            worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
}

int coveredPixels(const std::vector<std::uint8_t>& rgba, const std::vector<std::uint8_t>& background)
{
    int n = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4)
        n += std::abs(int(rgba[i]) - int(background[i])) + std::abs(int(rgba[i + 2]) - int(background[i + 2])) > 30;
    return n;
}

const StandardView kViews[] = {StandardView::Anterior, StandardView::Posterior, StandardView::Left,
                               StandardView::Right,    StandardView::Superior,  StandardView::Inferior};

} // namespace

// 13.1: a left-handed voxel-to-world matrix (negative determinant) is rendered front to back like
// its right-handed twin, in memory and through every writer and reader.
TEST(GridGeometry, LeftHandedGridsRenderLikeRightHandedOnesInEveryFormat)
{
    context();
    const double opacityPerMm = 0.06; // semi-transparent, so that the compositing order shows
    const Object right = makeObject(scaledGrid(2.0), false);
    const Object left = makeObject(scaledGrid(2.0), true);
    ASSERT_LT(glm::determinant(glm::dmat3(left.ct.grid.voxelToWorld)), 0.0);
    TempDir dir;
    std::vector<std::pair<std::string, Object>> cases;
    cases.emplace_back("left-handed in memory", makeObject(scaledGrid(2.0), true));
    for (const char* extension : {".nii.gz", ".mhd", ".nhdr", ".vti"})
        for (const bool flip : {false, true}) {
            const std::string stem = std::string(flip ? "left" : "right") + extension;
            writeObject(flip ? left : right, dir / ("ct-" + stem), dir / ("labels-" + stem));
            cases.emplace_back(stem, loadObject(dir / ("ct-" + stem), dir / ("labels-" + stem)));
        }
    for (const StandardView view : kViews) {
        const auto expected = render(right.ct, right.labels, view, opacityPerMm);
        for (const auto& [name, o] : cases) {
            const auto image = render(o.ct, o.labels, view, opacityPerMm);
            // Same samples at the same world positions: only float rounding of the texture
            // coordinates may differ (1/255 at most, a trilinear weight rounded the other way).
            EXPECT_LE(maxChannelDifference(image, expected), 1)
                << name << ", view " << int(view) << ": PSNR "
                << compareImages(image, expected, kImagePx, kImagePx).psnrDb << " dB";
        }
    }
}

// 13.2, 13.3, 13.10: from 1e-4 mm to 1e4 mm voxels, through a NIfTI file and the loader, an
// opaque object looks the same: near and far planes follow the volume, the loader's degenerate-
// axes test is scale-free. Opacity 1 per mm is exactly opaque for every step length, so the
// pictures are comparable across scales without rescaling the transfer function.
TEST(GridGeometry, OpaqueObjectLooksTheSameFromTenthOfMicronToTenMetreVoxels)
{
    context();
    const Object reference = makeObject(scaledGrid(3.0), false);
    TempDir dir;
    for (const StandardView view : {StandardView::Anterior, StandardView::Left, StandardView::Superior}) {
        const auto expected = render(reference.ct, reference.labels, view, 1.0);
        const Object empty = makeObject(scaledGrid(3.0), false);
        ASSERT_GT(coveredPixels(expected, render(empty.ct, empty.labels, StandardView::Anterior, 0.0)), 150)
            << "the reference must show the object";
        for (const double voxelMm : {0.1, 0.01, 1e-3, 1e-4, 1e4}) {
            const Object o = makeObject(scaledGrid(voxelMm), false);
            const std::string stem = std::to_string(voxelMm) + ".nii";
            writeVolume(o.ct, dir / ("ct-" + stem));
            writeLabelMap(o.labels, dir / ("labels-" + stem));
            const Object loaded = loadObject(dir / ("ct-" + stem), dir / ("labels-" + stem));
            const auto image = render(loaded.ct, loaded.labels, view, 1.0);
            EXPECT_GE(compareImages(image, expected, kImagePx, kImagePx).psnrDb, 40.0)
                << voxelMm << " mm voxels, view " << int(view);
        }
    }
}
