// Readers: round trips through every format on files the tests write, and the hostile inputs
// our header validation must reject with a message naming the file and the problem.
#include <clocale>
#include <cmath>
#include <cstring>
#include <sstream>

#include <zlib.h>

#include "HostileFiles.hpp"
#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/VolumeIO.hpp"

using namespace ves;
using namespace ves::test;
using ves::hostile::NiftiBytes;

namespace {

glm::dmat4 obliqueMatrix()
{
    // Axes permuted and flipped (a 90 degree rotation about z), anisotropic spacing, offset.
    glm::dmat4 m(0.0);
    m[0] = glm::dvec4(0, 0.8, 0, 0);
    m[1] = glm::dvec4(-1.2, 0, 0, 0);
    m[2] = glm::dvec4(0, 0, 2.5, 0);
    m[3] = glm::dvec4(10, -20, 30, 1);
    return m;
}

void expectSameVolume(const Volume& a, const Volume& b)
{
    ASSERT_EQ(a.grid.dims, b.grid.dims);
    EXPECT_TRUE(a.grid.sameGridAs(b.grid, 1e-3)) << a.grid.describe() << " vs " << b.grid.describe();
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t i = 0; i < a.values.size(); ++i)
        ASSERT_FLOAT_EQ(a.values[i], b.values[i]) << "voxel " << i;
}

Volume load(const std::filesystem::path& path)
{
    Diagnostics d;
    return loadVolume(path, d);
}

} // namespace

TEST(VolumeIO, NiftiRoundTripKeepsValuesAndObliqueGeometry)
{
    TempDir dir;
    const Volume v = rampVolume({5, 4, 3}, obliqueMatrix());
    for (const char* name : {"ct.nii", "ct.nii.gz"}) {
        writeVolume(v, dir / name);
        expectSameVolume(load(dir / name), v);
    }
}

TEST(VolumeIO, VtiRoundTripKeepsDirection)
{
    TempDir dir;
    const Volume v = rampVolume({5, 4, 3}, obliqueMatrix());
    writeVolume(v, dir / "ct.vti");
    expectSameVolume(load(dir / "ct.vti"), v);
}

TEST(VolumeIO, MetaImageHeaderIsReadInLpsAndConvertedToRas)
{
    TempDir dir;
    std::vector<std::int16_t> data(4 * 3 * 2);
    for (std::size_t i = 0; i < data.size(); ++i)
        data[i] = static_cast<std::int16_t>(i * 7 - 40);
    writeText(dir / "ct.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 0.5 0.25 1.5\n"
                              "Offset = 10 20 30\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_SHORT\n"
                              "ElementDataFile = ct.raw\n");
    std::ofstream(dir / "ct.raw", std::ios::binary).write(reinterpret_cast<const char*>(data.data()), 48);
    const Volume v = load(dir / "ct.mhd");
    EXPECT_EQ(v.grid.dims, glm::ivec3(4, 3, 2));
    EXPECT_NEAR(v.grid.spacingMm().x, 0.5, 1e-9);
    EXPECT_NEAR(v.grid.spacingMm().y, 0.25, 1e-9);
    EXPECT_NEAR(v.grid.spacingMm().z, 1.5, 1e-9);
    const glm::dvec3 origin = v.grid.worldOf(glm::dvec3(0));
    EXPECT_NEAR(origin.x, -10, 1e-9); // LPS x = 10 is RAS x = -10
    EXPECT_NEAR(origin.y, -20, 1e-9);
    EXPECT_NEAR(origin.z, 30, 1e-9);
    EXPECT_FLOAT_EQ(v.at(3, 2, 1), 23 * 7 - 40);
}

TEST(VolumeIO, NrrdRasAndLpsSpacesGiveTheSameWorldPositions)
{
    TempDir dir;
    std::vector<float> data(12 * 2 * 2);
    for (std::size_t i = 0; i < data.size(); ++i)
        data[i] = static_cast<float>(i);
    for (const std::string space : {"right-anterior-superior", "left-posterior-superior"}) {
        const double sign = space[0] == 'r' ? 1.0 : -1.0;
        std::ostringstream h;
        h << "NRRD0004\ntype: float\ndimension: 3\nspace: " << space << "\nsizes: 12 2 2\n"
          << "space directions: (" << 0.5 * sign << ",0,0) (0," << 0.25 * sign << ",0) (0,0,1.5)\n"
          << "space origin: (" << 5 * sign << "," << 6 * sign << ",7)\nendian: little\nencoding: raw\n\n";
        std::string content = h.str();
        content.append(reinterpret_cast<const char*>(data.data()), data.size() * 4);
        writeText(dir / "v.nrrd", content);
        const Volume v = load(dir / "v.nrrd");
        EXPECT_EQ(v.grid.dims, glm::ivec3(12, 2, 2));
        const glm::dvec3 p = v.grid.worldOf(glm::dvec3(1, 1, 1));
        EXPECT_NEAR(p.x, 5.5, 1e-9) << space;
        EXPECT_NEAR(p.y, 6.25, 1e-9) << space;
        EXPECT_NEAR(p.z, 8.5, 1e-9) << space;
        EXPECT_FLOAT_EQ(v.at(11, 1, 1), 47.0f);
    }
}

// The degenerate-axes check is scale-free: tenth-of-a-micron and ten-metre voxels
// load with their geometry, while parallel or zero axes are refused at any scale (the hostile
// catalogue holds those).
TEST(VolumeIO, TinyAndHugeVoxelsLoadWithTheirSpacing)
{
    TempDir dir;
    for (const double voxelMm : {1e-4, 1e-6, 1e4}) {
        glm::dmat4 m(voxelMm);
        m[3] = glm::dvec4(1e-3, 2.0, -5.0, 1.0);
        const Volume v = rampVolume({10, 3, 2}, m); // NRRD needs > 9 samples along x
        writeVolume(v, dir / "v.nii");
        const Volume fromNifti = load(dir / "v.nii");
        expectSameVolume(fromNifti, v);
        EXPECT_NEAR(fromNifti.grid.spacingMm().y / voxelMm, 1.0, 1e-6); // NIfTI stores float32
        std::string nrrd = "NRRD0004\ntype: float\ndimension: 3\nspace: right-anterior-superior\nsizes: 10 3 2\n";
        std::ostringstream axes;
        axes.precision(17);
        axes << "space directions: (" << voxelMm << ",0,0) (0," << voxelMm << ",0) (0,0," << voxelMm
             << ")\nspace origin: (0,0,0)\nendian: little\nencoding: raw\n\n";
        nrrd += axes.str();
        nrrd.append(reinterpret_cast<const char*>(v.values.data()), v.values.size() * sizeof(float));
        writeText(dir / "v.nrrd", nrrd);
        const Volume fromNrrd = load(dir / "v.nrrd");
        EXPECT_NEAR(fromNrrd.grid.spacingMm().x / voxelMm, 1.0, 1e-12);
        EXPECT_NEAR(fromNrrd.grid.spacingMm().z / voxelMm, 1.0, 1e-12);
    }
}

TEST(VolumeIO, SpacingsLoadRightUnderACommaDecimalLocale)
{
    if (!std::setlocale(LC_ALL, "de_DE.UTF-8") && !std::setlocale(LC_ALL, "sv_SE.UTF-8"))
        GTEST_SKIP() << "no comma-decimal locale installed (locales package)";
    TempDir dir;
    std::string content =
        "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 10 1 1\nspacings: 0.5 0.25 1.5\nencoding: raw\n\n";
    content.append(10, '\1');
    writeText(dir / "v.nrrd", content);
    const Volume v = load(dir / "v.nrrd");
    std::setlocale(LC_ALL, "C");
    EXPECT_NEAR(v.grid.spacingMm().x, 0.5, 1e-9);
    EXPECT_NEAR(v.grid.spacingMm().y, 0.25, 1e-9);
    EXPECT_NEAR(v.grid.spacingMm().z, 1.5, 1e-9);
}

TEST(VolumeIO, NanAndInfVoxelsAreReplacedWithAWarning)
{
    TempDir dir;
    Volume v = rampVolume({3, 3, 3}, glm::dmat4(1.0));
    v.values[4] = std::nanf("");
    v.values[5] = INFINITY;
    writeVolume(v, dir / "nan.nii");
    Diagnostics d;
    const Volume loaded = loadVolume(dir / "nan.nii", d);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("2 voxels"), std::string::npos);
    for (float f : loaded.values)
        EXPECT_TRUE(std::isfinite(f));
    EXPECT_FLOAT_EQ(loaded.values[4], -500.0f);
}

TEST(VolumeIO, LabelMapWithFractionalValuesIsRejected)
{
    TempDir dir;
    Volume v = rampVolume({3, 3, 3}, glm::dmat4(1.0));
    v.values[2] = 0.5f;
    writeVolume(v, dir / "prob.nii");
    Diagnostics d;
    expectThrowsWith([&] { loadLabelMap(dir / "prob.nii", d); }, {"prob.nii", "integer"});
}

TEST(VolumeIO, LabelMapRoundTrip)
{
    TempDir dir;
    VolumeGrid g;
    g.dims = {4, 4, 4};
    std::vector<std::int64_t> raw(64, 0);
    raw[5] = 300;
    raw[6] = 7;
    const LabelMap map = makeLabelMap(g, ScalarType::UInt16, raw, "x");
    writeLabelMap(map, dir / "l.nii.gz");
    Diagnostics d;
    const LabelMap back = loadLabelMap(dir / "l.nii.gz", d);
    EXPECT_EQ(back.labelValues, map.labelValues);
    EXPECT_EQ(back.segmentIndex, map.segmentIndex);
}

// --- hostile inputs ---------------------------------------------------------------------------

TEST(VolumeIO, HostileMissingFileAndUnknownFormat)
{
    TempDir dir;
    expectThrowsWith([&] { load(dir / "nothing.nii"); }, {"nothing.nii", "not found"});
    writeText(dir / "notes.txt", "hello");
    expectThrowsWith([&] { load(dir / "notes.txt"); }, {"notes.txt", "unknown volume format"});
}

TEST(VolumeIO, HostileNiftiHeaderProblems)
{
    TempDir dir;
    const auto p = dir / "h.nii";
    struct Case {
        std::function<void(NiftiBytes&)> corrupt;
        std::size_t dataBytes;
        std::string fragment;
    };
    const std::vector<Case> cases = {
        {[](NiftiBytes& h) { h.set<std::int16_t>(42, 0); }, 0, "not all positive"},
        {[](NiftiBytes& h) { h.set<std::int16_t>(44, -4); }, 0, "not all positive"},
        {[](NiftiBytes& h) {
             h.set<std::int16_t>(42, 32767);
             h.set<std::int16_t>(44, 32767);
             h.set<std::int16_t>(46, 32767);
         },
         0, "exceed the limit"},
        {[](NiftiBytes& h) { h.set<std::int16_t>(72, 32); }, 128, "bitpix 32 disagrees"},
        {[](NiftiBytes& h) {
             h.set<std::int16_t>(70, 1536);
             h.set<std::int16_t>(72, 128);
         },
         1024, "datatype 1536 is not supported"},
        {[](NiftiBytes& h) { h.set<float>(108, 100000.0f); }, 128, "truncated"},
        {[](NiftiBytes& h) { h.set<std::int16_t>(40, 9); }, 128, "dim[0] = 9"},
        {[](NiftiBytes& h) { std::memcpy(h.bytes.data() + 344, "abc\0", 4); }, 128, "magic"},
        {[](NiftiBytes&) {}, 10, "truncated"},
    };
    for (const Case& c : cases) {
        NiftiBytes h({4, 4, 4});
        c.corrupt(h);
        h.write(p, c.dataBytes);
        expectThrowsWith([&] { load(p); }, {"h.nii", c.fragment});
    }
}

TEST(VolumeIO, HostileTruncatedGzipNifti)
{
    TempDir dir;
    writeVolume(rampVolume({20, 20, 20}, glm::dmat4(1.0)), dir / "full.nii.gz");
    std::ifstream in(dir / "full.nii.gz", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    writeText(dir / "cut.nii.gz", bytes.substr(0, bytes.size() / 2));
    expectThrowsWith([&] { load(dir / "cut.nii.gz"); }, {"cut.nii.gz"});
}

TEST(VolumeIO, HostileMetaImageProblems)
{
    TempDir dir;
    const auto p = dir / "m.mha";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"NDims = 4\nDimSize = 2 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "NDims"},
        {"NDims = -1\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "NDims"},
        {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_QUAD\nElementDataFile = LOCAL\n", "ElementType"},
        {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = slice%03d.raw 1 10 0\n", "pattern"},
        {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LIST\n", "pattern"},
        {"NDims = 3\nDimSize = 2000000 2000000 2000000\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "limit"},
        {"NDims = 3\nDimSize = 4 4 4\nElementType = MET_SHORT\nElementDataFile = LOCAL\nabc", "truncated"},
        {"NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n", "ElementDataFile"},
    };
    for (const auto& [header, fragment] : cases) {
        writeText(p, "ObjectType = Image\n" + header);
        expectThrowsWith([&] { load(p); }, {"m.mha", fragment});
    }
}

TEST(VolumeIO, HostileNrrdProblems)
{
    TempDir dir;
    const auto p = dir / "n.nrrd";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"type: uchar\nsizes: 20 2 2\ndimension: 3\nencoding: raw\n\n", "before 'dimension'"},
        {"type: uchar\ndimension: -1\nsizes: 20 2 2\nencoding: raw\n\n", "dimension"},
        {"type: uchar\ndimension: 3\nsizes: 0 0 0\nencoding: raw\n\n", "positive"},
        {"type: uchar\ndimension: 3\nsizes: 20 2 2\nencoding: raw\ndata file: s%03d.raw 0 9 0\n\n", "pattern"},
        {"type: uchar\ndimension: 3\nsizes: 20 2 2\nencoding: raw\n\nabc", "truncated"},
        {"type: uchar\ndimension: 3\nsizes: 20 2 2\nencoding: bzip2\n\n", "encoding"},
        // Found by fuzzing (tests/fuzz/regressions/volume): each made VTK 9.1 hang, run out of
        // memory or crash behind a header we had accepted.
        {"type: uchar\ndimension: 3\nsizes: 20 2 2\nencoding: raw\ndata file: a.raw\ndatafile: b.raw\n\n",
         "given twice"},
        {"type: uchar\ndimEnsion: 3\nsizes: 20 2 2\nencoding: raw\n\n", "dimEnsion"},
        {std::string("type: uchar\ndimension: 3\nsiz\0es: 20 2 2\nencoding: raw\n\n", 55), "NUL"},
    };
    for (const auto& [header, fragment] : cases) {
        writeText(p, "NRRD0004\n" + header);
        expectThrowsWith([&] { load(p); }, {"n.nrrd", fragment});
    }
}

TEST(VolumeIO, HostileVtiDeepNestingAndTruncatedAppendedData)
{
    TempDir dir;
    std::string deep = "<?xml version=\"1.0\"?><VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 1 0 1 0 1\">";
    for (int i = 0; i < 100000; ++i)
        deep += "<a>";
    writeText(dir / "deep.vti", deep);
    expectThrowsWith([&] { load(dir / "deep.vti"); }, {"deep.vti", "nested"});

    writeVolume(rampVolume({8, 8, 8}, glm::dmat4(1.0)), dir / "full.vti");
    std::ifstream in(dir / "full.vti", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    writeText(dir / "cut.vti", bytes.substr(0, bytes.size() - 200));
    expectThrowsWith([&] { load(dir / "cut.vti"); }, {"cut.vti"});

    // A DataArray format VTK does not know (found by the fuzzer: VTK then read the appended block
    // unchecked and allocated 600 MB) is refused by name before VTK sees the file.
    const std::string::size_type at = bytes.find("format=\"");
    ASSERT_NE(at, std::string::npos);
    std::string odd = bytes;
    odd.replace(at, std::string("format=\"").size(), "format=\"x");
    writeText(dir / "odd.vti", odd);
    expectThrowsWith([&] { load(dir / "odd.vti"); }, {"odd.vti", "format", "ascii, binary or appended"});
}

// --- real data ------------------------------------------------------------------------------------

TEST(VolumeIO, RealTotalSegmentatorCtAndLabelsLoadWithTheRightGeometry)
{
    const auto dir = realDataDir();
    if (!std::filesystem::exists(dir / "ct.nii.gz"))
        GTEST_SKIP() << "real data not found at " << dir << " (the real data set is optional)";
    Diagnostics d;
    const Volume ct = loadVolume(dir / "ct.nii.gz", d);
    EXPECT_EQ(ct.grid.dims, glm::ivec3(122, 101, 112));
    const glm::dvec3 s = ct.grid.spacingMm();
    EXPECT_NEAR(s.x, 3.0, 1e-3);
    EXPECT_NEAR(s.y, 3.0, 1e-3);
    EXPECT_NEAR(s.z, 3.0, 1e-3);
    const auto [lo, hi] = ct.valueRange();
    EXPECT_LT(lo, -900.0f);
    EXPECT_GT(hi, 500.0f);
    const LabelMap labels = loadLabelMap(dir / "labels.nii.gz", d);
    EXPECT_TRUE(labels.grid.sameGridAs(ct.grid));
    EXPECT_EQ(labels.segmentCount(), 59u); // background + 58 structures
}
