// Valid but unusual volume files, each written here byte by byte the way a scanner tool or library
// writes it, and opened through the core: big-endian data, short first axes, file names with
// spaces, NIfTI-2, two-file NIfTI pairs, 4D series, a header with no orientation, several gzip
// members. The oracle is the ramp each file stores (value = i + 10 j + 100 k - 500 at voxel
// (i, j, k)) and the geometry its header states, both written down here, not read back by the
// code under test.
#include <cmath>
#include <cstring>

#include <zlib.h>

#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/VolumeIO.hpp"

using namespace ves;
using namespace ves::test;

namespace {

std::int16_t rampValue(int i, int j, int k)
{
    return static_cast<std::int16_t>(i + 10 * j + 100 * k - 500);
}

// The ramp as int16 voxels (x fastest), in the byte order asked for.
std::string rampBytes(glm::ivec3 dims, bool bigEndian)
{
    std::string bytes;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const auto v = static_cast<std::uint16_t>(rampValue(i, j, k));
                const char lo = static_cast<char>(v & 0xff), hi = static_cast<char>(v >> 8);
                bytes += bigEndian ? std::string{hi, lo} : std::string{lo, hi};
            }
    return bytes;
}

std::string gzipped(const std::string& bytes)
{
    z_stream z{};
    if (deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("zlib");
    std::string out(deflateBound(&z, bytes.size()) + 32, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

void expectRamp(const Volume& v, glm::ivec3 dims)
{
    ASSERT_EQ(v.grid.dims, dims);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i)
                ASSERT_EQ(v.at(i, j, k), rampValue(i, j, k)) << "voxel " << i << "," << j << "," << k;
}

void expectWorld(const Volume& v, glm::dvec3 voxel, glm::dvec3 worldMm)
{
    const glm::dvec3 got = v.grid.worldOf(voxel);
    EXPECT_NEAR(got.x, worldMm.x, 1e-6);
    EXPECT_NEAR(got.y, worldMm.y, 1e-6);
    EXPECT_NEAR(got.z, worldMm.z, 1e-6);
}

Volume load(const std::filesystem::path& path, Diagnostics& d)
{
    return loadVolume(path, d);
}

std::string joined(const Diagnostics& d)
{
    std::string all;
    for (const std::string& w : d.warnings)
        all += w + "\n";
    return all;
}

const glm::ivec3 kDims(4, 3, 5);

// A NIfTI-1 header (348 bytes) for kDims int16 voxels (`volumes` of them), sform = diag(spacing) + origin, in either
// byte order; `magic` "n+1" (one file, vox_offset 352) or "ni1" (a .hdr beside its .img).
std::string nifti1Header(int volumes, bool bigEndian, const char* magic, bool withSform = true)
{
    std::string h(348, '\0');
    const auto put = [&](std::size_t offset, auto value) {
        char raw[sizeof(value)];
        std::memcpy(raw, &value, sizeof(value));
        if (bigEndian)
            std::reverse(raw, raw + sizeof(value));
        std::memcpy(h.data() + offset, raw, sizeof(value));
    };
    put(0, std::int32_t(348));
    put(40, std::int16_t(volumes > 1 ? 4 : 3));
    for (int a = 0; a < 3; ++a)
        put(42 + 2 * static_cast<std::size_t>(a), std::int16_t(kDims[a]));
    put(48, std::int16_t(volumes));
    for (int a = 4; a < 7; ++a)
        put(50 + 2 * static_cast<std::size_t>(a - 4), std::int16_t(1));
    put(70, std::int16_t(4));  // int16
    put(72, std::int16_t(16)); // bitpix
    const float pixdim[4] = {1.0f, 0.5f, 0.75f, 2.0f};
    for (int a = 0; a < 4; ++a)
        put(76 + 4 * static_cast<std::size_t>(a), pixdim[a]);
    put(108, std::string(magic) == "ni1" ? 0.0f : 352.0f);
    put(112, 1.0f);
    if (withSform) {
        put(254, std::int16_t(1));
        const float rows[3][4] = {{0.5f, 0, 0, -10}, {0, 0.75f, 0, 20}, {0, 0, 2.0f, 30}};
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                put(280 + 16 * static_cast<std::size_t>(r) + 4 * static_cast<std::size_t>(c), rows[r][c]);
    }
    std::memcpy(h.data() + 344, magic, 3);
    return h;
}

// A NIfTI-2 header (540 bytes) for the same grid as nifti1Header's.
std::string nifti2Header(glm::ivec3 dims)
{
    std::string h(540, '\0');
    const auto put = [&](std::size_t offset, auto value) { std::memcpy(h.data() + offset, &value, sizeof(value)); };
    put(0, std::int32_t(540));
    std::memcpy(h.data() + 4, "n+2\0\r\n\032\n", 8);
    put(12, std::int16_t(4));
    put(14, std::int16_t(16));
    put(16, std::int64_t(3));
    for (int a = 0; a < 3; ++a)
        put(24 + 8 * static_cast<std::size_t>(a), std::int64_t(dims[a]));
    for (int a = 3; a < 7; ++a)
        put(24 + 8 * static_cast<std::size_t>(a), std::int64_t(1));
    put(168, std::int64_t(544)); // vox_offset
    put(176, 1.0);               // scl_slope
    put(348, std::int32_t(1));   // sform_code
    const double rows[3][4] = {{0.5, 0, 0, -10}, {0, 0.75, 0, 20}, {0, 0, 2.0, 30}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            put(400 + 32 * static_cast<std::size_t>(r) + 8 * static_cast<std::size_t>(c), rows[r][c]);
    return h;
}

} // namespace

TEST(UnusualVolumeFiles, BigEndianNrrdOpensWithItsValues)
{
    TempDir dir;
    for (const bool gzip : {false, true}) {
        const auto p = dir / (gzip ? "be-gz.nrrd" : "be.nrrd");
        const std::string data = rampBytes(kDims, true);
        writeText(p, std::string("NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 5\nendian: big\nencoding: ") +
                         (gzip ? "gzip" : "raw") +
                         "\nspace: RAS\nspace directions: (2,0,0) (0,3,0) (0,0,4)\n"
                         "space origin: (1,2,3)\n\n" +
                         (gzip ? gzipped(data) : data));
        Diagnostics d;
        const Volume v = load(p, d);
        expectRamp(v, kDims);
        expectWorld(v, {1, 2, 3}, {3, 8, 15});
    }
}

TEST(UnusualVolumeFiles, ShortFirstAxesAreVoxelsNotVectorComponents)
{
    TempDir dir;
    for (const glm::ivec3 dims : {glm::ivec3(3, 20, 20), glm::ivec3(4, 4, 4), glm::ivec3(8, 11, 12)}) {
        const std::string sizes = std::to_string(dims.x) + " " + std::to_string(dims.y) + " " + std::to_string(dims.z);
        const auto nrrd = dir / "short.nrrd";
        writeText(nrrd, "NRRD0004\ntype: short\ndimension: 3\nsizes: " + sizes +
                            "\nkinds: domain domain domain\nencoding: gzip\n\n" + gzipped(rampBytes(dims, false)));
        Diagnostics d;
        expectRamp(load(nrrd, d), dims);
        const auto mha = dir / "short.mha";
        writeText(mha, "ObjectType = Image\nNDims = 3\nDimSize = " + sizes +
                           "\nElementType = MET_SHORT\nElementDataFile = LOCAL\n" + rampBytes(dims, false));
        expectRamp(load(mha, d), dims);
    }
}

TEST(UnusualVolumeFiles, MetaImageDataFileWithASpaceInItsName)
{
    TempDir dir;
    writeText(dir / "ct scan.raw", rampBytes(kDims, false));
    writeText(dir / "ct.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 4 3 5\nElementType = MET_SHORT\n"
                              "ElementSpacing = 1 1 1\nElementDataFile = ct scan.raw\n");
    Diagnostics d;
    expectRamp(load(dir / "ct.mhd", d), kDims);
    // A printf pattern and LIST remain file lists, which are refused.
    writeText(dir / "list.mhd", "NDims = 3\nDimSize = 4 3 5\nElementType = MET_SHORT\nElementDataFile = LIST\n");
    expectThrowsWith([&] { load(dir / "list.mhd", d); }, {"list.mhd", "pattern or list"});
}

TEST(UnusualVolumeFiles, BigEndianMetaImageWithAHeaderSkip)
{
    TempDir dir;
    writeText(dir / "ct.raw", std::string(16, 'x') + rampBytes(kDims, true));
    writeText(dir / "ct.mhd", "NDims = 3\nDimSize = 4 3 5\nElementType = MET_SHORT\nBinaryDataByteOrderMSB = True\n"
                              "HeaderSize = 16\nElementDataFile = ct.raw\n");
    Diagnostics d;
    expectRamp(load(dir / "ct.mhd", d), kDims);
    writeText(dir / "end.mhd", "NDims = 3\nDimSize = 4 3 5\nElementType = MET_SHORT\nElementByteOrderMSB = True\n"
                               "HeaderSize = -1\nElementDataFile = ct.raw\n");
    expectRamp(load(dir / "end.mhd", d), kDims);
}

TEST(UnusualVolumeFiles, NiftiInBothByteOrdersAndAsNifti2)
{
    TempDir dir;
    for (const bool bigEndian : {false, true}) {
        const auto p = dir / (bigEndian ? "be.nii.gz" : "le.nii");
        const std::string file = nifti1Header(1, bigEndian, "n+1") + std::string(4, '\0') + rampBytes(kDims, bigEndian);
        writeText(p, bigEndian ? gzipped(file) : file);
        Diagnostics d;
        const Volume v = load(p, d);
        expectRamp(v, kDims);
        expectWorld(v, {2, 1, 3}, {-9, 20.75, 36});
        EXPECT_TRUE(d.warnings.empty()) << joined(d);
    }
    const auto p2 = dir / "two.nii";
    writeText(p2, nifti2Header(kDims) + std::string(4, '\0') + rampBytes(kDims, false));
    Diagnostics d;
    const Volume v = load(p2, d);
    expectRamp(v, kDims);
    expectWorld(v, {2, 1, 3}, {-9, 20.75, 36});
}

TEST(UnusualVolumeFiles, TwoFileNiftiOpensFromItsHeaderOrItsImage)
{
    TempDir dir;
    writeText(dir / "ct.hdr", nifti1Header(1, false, "ni1"));
    writeText(dir / "ct.img", rampBytes(kDims, false));
    for (const char* name : {"ct.hdr", "ct.img"}) {
        Diagnostics d;
        const Volume v = load(dir / name, d);
        expectRamp(v, kDims);
        expectWorld(v, {2, 1, 3}, {-9, 20.75, 36});
    }
    std::filesystem::remove(dir / "ct.img");
    Diagnostics d;
    expectThrowsWith([&] { load(dir / "ct.hdr", d); }, {"ct.hdr", "ct.img", "missing"});
    writeText(dir / "lone.img", rampBytes(kDims, false));
    expectThrowsWith([&] { load(dir / "lone.img", d); }, {"lone.img", "lone.hdr"});
}

TEST(UnusualVolumeFiles, AnalyzeHeaderIsRefusedByName)
{
    TempDir dir;
    std::string h = nifti1Header(1, false, "ni1");
    std::memset(h.data() + 344, 0, 4);
    writeText(dir / "old.hdr", h);
    writeText(dir / "old.img", rampBytes(kDims, false));
    Diagnostics d;
    expectThrowsWith([&] { load(dir / "old.hdr", d); }, {"old.hdr", "Analyze 7.5", "convert it to NIfTI"});
}

TEST(UnusualVolumeFiles, FourDimensionalNiftiShowsItsFirstVolumeWithAWarning)
{
    TempDir dir;
    const std::string first = rampBytes(kDims, false);
    const std::string bytes = nifti1Header(3, false, "n+1");
    writeText(dir / "series.nii", bytes + std::string(4, '\0') + first + std::string(first.size() * 2, '\x7f'));
    Diagnostics d;
    const Volume v = load(dir / "series.nii", d);
    expectRamp(v, kDims);
    EXPECT_NE(joined(d).find("holds 3 volumes"), std::string::npos) << joined(d);
}

TEST(UnusualVolumeFiles, NiftiWithoutOrientationWarnsThatLeftAndRightAreUnknown)
{
    TempDir dir;
    writeText(dir / "bare.nii", nifti1Header(1, false, "n+1", false) + std::string(4, '\0') + rampBytes(kDims, false));
    Diagnostics d;
    const Volume v = load(dir / "bare.nii", d);
    expectRamp(v, kDims);
    expectWorld(v, {2, 1, 3}, {1.0, 0.75, 6.0}); // pixdim spacing, no origin
    EXPECT_NE(joined(d).find("left and right are unknown"), std::string::npos) << joined(d);
}

TEST(UnusualVolumeFiles, GzipOfSeveralMembersIsReadToTheEnd)
{
    TempDir dir;
    const std::string file = nifti1Header(1, false, "n+1") + std::string(4, '\0') + rampBytes(kDims, false);
    const std::size_t half = 352 + 40; // the header whole in the first member, the voxels split
    writeText(dir / "members.nii.gz", gzipped(file.substr(0, half)) + gzipped(file.substr(half)));
    Diagnostics d;
    expectRamp(load(dir / "members.nii.gz", d), kDims);
    // Cut in the middle of the second member: truncated, by name.
    const std::string firstMember = gzipped(file.substr(0, half)), secondMember = gzipped(file.substr(half));
    writeText(dir / "cut.nii.gz", firstMember + secondMember.substr(0, secondMember.size() / 3));
    expectThrowsWith([&] { load(dir / "cut.nii.gz", d); }, {"cut.nii.gz", "truncated"});
}

TEST(UnusualVolumeFiles, EightBitLabelMapDecodesToItsSegments)
{
    TempDir dir;
    std::string labels;
    for (int i = 0; i < kDims.x * kDims.y * kDims.z; ++i)
        labels += static_cast<char>(i % 3 == 0 ? 0 : i % 3 == 1 ? 7 : 200);
    writeText(dir / "labels.nrrd",
              "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 5\nencoding: gzip\n\n" + gzipped(labels));
    Diagnostics d;
    const LabelMap map = loadLabelMap(dir / "labels.nrrd", d);
    ASSERT_EQ(map.labelValues, (std::vector<std::int64_t>{0, 7, 200}));
    for (int i = 0; i < kDims.x * kDims.y * kDims.z; ++i)
        ASSERT_EQ(map.segmentIndex[static_cast<std::size_t>(i)], i % 3) << "voxel " << i;
}

TEST(UnusualVolumeFiles, VtiWithItsValuesOnCellsHasOneVoxelPerCell)
{
    TempDir dir;
    std::string values;
    for (int k = 0; k < kDims.z; ++k)
        for (int j = 0; j < kDims.y; ++j)
            for (int i = 0; i < kDims.x; ++i)
                values += std::to_string(rampValue(i, j, k)) + " ";
    // 5 x 4 x 6 points: 4 x 3 x 5 cells.
    writeText(dir / "cells.vti",
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "<ImageData WholeExtent=\"0 4 0 3 0 5\" Origin=\"1 2 3\" Spacing=\"2 3 4\">\n"
              "<Piece Extent=\"0 4 0 3 0 5\">\n<PointData>\n</PointData>\n<CellData Scalars=\"ct\">\n"
              "<DataArray type=\"Int16\" Name=\"ct\" format=\"ascii\">\n" +
                  values + "\n</DataArray>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
    Diagnostics d;
    const Volume v = load(dir / "cells.vti", d);
    expectRamp(v, kDims);
    expectWorld(v, {0, 0, 0}, {2, 3.5, 5}); // the first cell's centre
    expectWorld(v, {3, 2, 4}, {8, 9.5, 21});
}
