// DICOM series through GDCM: slices written here with GDCM, shuffled on disk, read back sorted by
// position with spacing from positions and the rescale applied; broken series are rejected.
#include "HostileFiles.hpp"
#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/VolumeIO.hpp"

using namespace ves;
using namespace ves::test;
using ves::hostile::writeDicomSlice;

TEST(Dicom, SeriesIsSortedByPositionWithSpacingFromPositionsAndRescale)
{
    TempDir dir;
    // Files named in an order unrelated to position.
    const double z[4] = {10.0, 12.5, 15.0, 17.5};
    const char* names[4] = {"c.dcm", "a.dcm", "d.dcm", "b.dcm"};
    for (int s = 0; s < 4; ++s)
        writeDicomSlice(dir / names[s], z[s], s, "1.2.3.4");
    Diagnostics d;
    const Volume v = loadVolume(dir.path(), d);
    ASSERT_EQ(v.grid.dims, glm::ivec3(12, 8, 4));
    EXPECT_NEAR(v.grid.spacingMm().x, 0.7, 1e-6);
    EXPECT_NEAR(v.grid.spacingMm().y, 0.9, 1e-6);
    EXPECT_NEAR(v.grid.spacingMm().z, 2.5, 1e-6);
    for (int s = 0; s < 4; ++s)
        EXPECT_FLOAT_EQ(v.at(5, 3, s), static_cast<float>(100 * s + 5)) << "slice " << s;
    // LPS (-20, 30, 10) is RAS (20, -30, 10).
    const glm::dvec3 o = v.grid.worldOf(glm::dvec3(0));
    EXPECT_NEAR(o.x, 20.0, 1e-6);
    EXPECT_NEAR(o.y, -30.0, 1e-6);
    EXPECT_NEAR(o.z, 10.0, 1e-6);
}

TEST(Dicom, MixedSeriesReadTheLargestWithAWarning)
{
    TempDir dir;
    for (int s = 0; s < 3; ++s)
        writeDicomSlice(dir / ("a" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.1");
    writeDicomSlice(dir / "other.dcm", 0.0, 0, "9.9");
    Diagnostics d;
    const Volume v = loadVolume(dir.path(), d);
    EXPECT_EQ(v.grid.dims.z, 3);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("2 series"), std::string::npos);
}

TEST(Dicom, BrokenSeriesAreRejected)
{
    {
        TempDir dir;
        writeDicomSlice(dir / "a.dcm", 0.0, 0, "1");
        writeDicomSlice(dir / "b.dcm", 0.0, 1, "1");
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"duplicate slice"});
    }
    {
        TempDir dir;
        for (double z : {0.0, 2.0, 4.0, 8.0, 10.0})
            writeDicomSlice(dir / ("s" + std::to_string(static_cast<int>(z)) + ".dcm"), z, 0, "1");
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"missing slices"});
    }
    {
        TempDir dir;
        writeDicomSlice(dir / "a.dcm", 0.0, 0, "1");
        writeDicomSlice(dir / "b.dcm", 2.0, 1, "1", 16);
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"pixels"});
    }
    {
        TempDir dir;
        const double tilted[6] = {1, 0, 0, 0, 0.8, 0.6};
        writeDicomSlice(dir / "a.dcm", 0.0, 0, "1");
        writeDicomSlice(dir / "b.dcm", 2.0, 1, "1", 12, tilted);
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"non-parallel"});
    }
    {
        TempDir dir;
        writeText(dir / "readme.txt", "not dicom");
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"no DICOM image files"});
    }
}
