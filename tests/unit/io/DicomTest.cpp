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

namespace {

// Turns a slice written by writeDicomSlice into a structured report: its SOP class, no pixels.
void makeStructuredReport(const std::filesystem::path& file)
{
    using ves::hostile::editDicomField;
    editDicomField(file, 0x0008, 0x0016, "UI", std::string("1.2.840.10008.5.1.4.1.1.88.11") + '\0');
    editDicomField(file, 0x7fe0, 0x0010, "");
    editDicomField(file, 0x0028, 0x0010, "");
}

void makeColour(const std::filesystem::path& file)
{
    using ves::hostile::editDicomField;
    editDicomField(file, 0x0028, 0x0002, "US", ves::hostile::usBytes(3));
    editDicomField(file, 0x0028, 0x0004, "CS", "RGB ");
}

} // namespace

TEST(Dicom, FilesBesideASeriesAreLeftOutAndImagesAmongThemNamedInAWarning)
{
    TempDir dir;
    for (int s = 0; s < 3; ++s)
        writeDicomSlice(dir / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.1");
    writeDicomSlice(dir / "report.dcm", 0.0, 0, "2.2");
    makeStructuredReport(dir / "report.dcm");
    {
        Diagnostics d;
        EXPECT_EQ(loadVolume(dir.path(), d).grid.dims, glm::ivec3(12, 8, 3));
        EXPECT_TRUE(d.warnings.empty()) << "a report beside a series is normal: " << d.warnings.front();
    }
    writeDicomSlice(dir / "photo.dcm", 20.0, 0, "3.3");
    makeColour(dir / "photo.dcm");
    {
        Diagnostics d;
        EXPECT_EQ(loadVolume(dir.path(), d).grid.dims, glm::ivec3(12, 8, 3));
        ASSERT_EQ(d.warnings.size(), 1u);
        EXPECT_NE(d.warnings[0].find("ignored 1 image file"), std::string::npos) << d.warnings[0];
        EXPECT_NE(d.warnings[0].find("photo.dcm is a colour image"), std::string::npos) << d.warnings[0];
    }
}

TEST(Dicom, AFolderWithoutSlicesNamesWhatItsFirstFileIs)
{
    TempDir dir;
    for (const char* name : {"b.dcm", "a.dcm"}) {
        writeDicomSlice(dir / name, 0.0, 0, "1");
        makeColour(dir / name);
    }
    writeDicomSlice(dir / "c.dcm", 0.0, 0, "1");
    makeStructuredReport(dir / "c.dcm");
    Diagnostics d;
    // An image among the refused files is the more telling one to name; in name order, a.dcm.
    expectThrowsWith([&] { loadVolume(dir.path(), d); },
                     {"none of its 3 files is a slice", "a.dcm is a colour image (CT Image Storage; Photometric "
                                                        "Interpretation RGB, 3 samples per pixel)"});
}
