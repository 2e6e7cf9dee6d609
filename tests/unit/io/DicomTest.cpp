// DICOM series through GDCM: slices written here with GDCM, shuffled on disk, read back sorted by
// position with spacing from positions and the rescale applied; broken series are rejected.
#include <array>
#include <cmath>
#include <numbers>

#include <gdcmTrace.h>

#include "HostileFiles.hpp"
#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/Dataset.hpp"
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

namespace {

using ves::hostile::editDicomField;

// The world (RAS) position of LPS `lps`.
glm::dvec3 rasOf(const glm::dvec3& lps)
{
    return {-lps.x, -lps.y, lps.z};
}

bool anyWarningHas(const Diagnostics& d, const std::vector<std::string>& fragments)
{
    for (const std::string& w : d.warnings) {
        bool all = true;
        for (const std::string& f : fragments)
            all = all && w.find(f) != std::string::npos;
        if (all)
            return true;
    }
    return false;
}

std::string allWarnings(const Diagnostics& d)
{
    std::string out;
    for (const std::string& w : d.warnings)
        out += w + "\n";
    return out;
}

// Rows about x by `degrees` (a gantry tilt): rows along x, columns in the y-z plane.
std::array<double, 6> tiltedRows(double degrees)
{
    const double t = degrees * std::numbers::pi / 180.0;
    return {1, 0, 0, 0, std::cos(t), std::sin(t)};
}

} // namespace

TEST(Dicom, GantryTiltedSeriesKeepsItsShearWithEachSliceAtItsStatedPosition)
{
    // Positions step along z only while the slice plane is tilted by 15 degrees about x, as a
    // tilted gantry records them; the same pixels untilted are the reference.
    TempDir tilted, plain;
    const auto rows = tiltedRows(15.0);
    for (int s = 0; s < 5; ++s) {
        const std::string name = "s" + std::to_string(4 - s) + ".dcm"; // name order is not position order
        writeDicomSlice(tilted / name, 2.0 * s, s, "1.2", 12, rows.data());
        writeDicomSlice(plain / name, 2.0 * s, s, "1.2");
    }
    Diagnostics d, dPlain;
    const Volume v = loadVolume(tilted.path(), d);
    const Volume reference = loadVolume(plain.path(), dPlain);
    ASSERT_EQ(v.grid.dims, glm::ivec3(12, 8, 5));
    EXPECT_TRUE(dPlain.warnings.empty()) << allWarnings(dPlain);
    EXPECT_TRUE(anyWarningHas(d, {tilted.path().string(), "gantry tilt of 15.0 degrees", "sheared"})) << allWarnings(d);
    EXPECT_EQ(v.values, reference.values) << "the same pixels in the same order";
    EXPECT_NEAR(v.grid.spacingMm().x, reference.grid.spacingMm().x, 1e-9);
    EXPECT_NEAR(v.grid.spacingMm().y, reference.grid.spacingMm().y, 1e-9);
    const glm::dvec3 row(rows[0], rows[1], rows[2]), col(rows[3], rows[4], rows[5]);
    for (int s = 0; s < 5; ++s) {
        const glm::dvec3 stated(-20.0, 30.0, 2.0 * s); // Image Position (Patient) of slice s
        for (const glm::ivec2 ij : {glm::ivec2(0, 0), glm::ivec2(11, 0), glm::ivec2(0, 7), glm::ivec2(11, 7)}) {
            const glm::dvec3 expected = rasOf(stated + 0.7 * ij.x * row + 0.9 * ij.y * col);
            const glm::dvec3 got = v.grid.worldOf(glm::dvec3(ij.x, ij.y, s));
            EXPECT_NEAR(glm::length(got - expected), 0.0, 1e-6) << "slice " << s << " pixel " << ij.x << "," << ij.y;
        }
    }
    // The untilted series keeps a plain orthogonal grid at the same positions.
    EXPECT_NEAR(glm::length(reference.grid.worldOf(glm::dvec3(0, 0, 4)) - rasOf({-20.0, 30.0, 8.0})), 0.0, 1e-9);
    // Sampling must resolve the distance between the tilted planes, 2 mm * cos 15 degrees.
    EXPECT_NEAR(v.grid.minSpacingMm(), 0.7, 1e-9);
    VolumeGrid thin = v.grid;
    thin.voxelToWorld[0] *= 10.0;
    thin.voxelToWorld[1] *= 10.0;
    EXPECT_NEAR(thin.minSpacingMm(), 2.0 * std::cos(15.0 * std::numbers::pi / 180.0), 1e-6);
}

TEST(Dicom, ShearedGridRoundTripsThroughNiftiAndLabelMapsOnItMatchTheCt)
{
    TempDir dir;
    const auto rows = tiltedRows(20.0);
    std::filesystem::create_directories(dir / "ct");
    for (int s = 0; s < 4; ++s)
        writeDicomSlice(dir / "ct" / ("s" + std::to_string(s) + ".dcm"), 3.0 * s, s, "1.2", 12, rows.data());
    Diagnostics d;
    const Volume ct = loadVolume(dir / "ct", d);
    // The sheared matrix passes the NIfTI reader's checks and comes back as it was (sform only).
    writeVolume(ct, dir / "ct.nii");
    Diagnostics dNifti;
    const Volume again = loadVolume(dir / "ct.nii", dNifti);
    EXPECT_TRUE(again.grid.sameGridAs(ct.grid, 1e-4)) << again.grid.describe() << " vs " << ct.grid.describe();
    // A label map computed on that grid (saved as NIfTI, as a segmentation tool does) matches the CT.
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    for (std::size_t i = 0; i < raw.size(); i += 3)
        raw[i] = 1;
    writeLabelMap(makeLabelMap(ct.grid, ScalarType::UInt8, raw, "t"), dir / "labels.nii");
    DatasetSpec spec;
    spec.ct = dir / "ct";
    spec.labels = dir / "labels.nii";
    Diagnostics dData;
    const Dataset data = loadDataset(spec, dData);
    ASSERT_TRUE(data.labels);
    EXPECT_TRUE(data.labels->grid.sameGridAs(data.ct.grid, 1e-4));
    EXPECT_EQ(data.labels->at(3, 0, 0), 1u);
    EXPECT_EQ(data.labels->at(4, 0, 0), 0u);
}

TEST(Dicom, TiltedSeriesWhoseSlicesStrayWithinThePlaneIsRefused)
{
    TempDir dir;
    const auto rows = tiltedRows(15.0);
    for (int s = 0; s < 5; ++s)
        writeDicomSlice(dir / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.2", 12, rows.data(),
                        {s == 3 ? -17.0 : -20.0, 30.0});
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"s3.dcm", "in the slice plane", "regular grid"});
}

TEST(Dicom, EnhancedMultiFrameCtIsRefusedByNameWithWhatToDo)
{
    TempDir dir;
    ves::hostile::writeEnhancedCt(dir / "enhanced.dcm", 6);
    for (const std::filesystem::path& given : {dir.path(), dir / "enhanced.dcm"}) {
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(given, d); },
                         {"enhanced.dcm", "an enhanced multi-frame CT image (Enhanced CT Image Storage, 6 frames",
                          "cannot read", "dcm2niix", "classic single-frame CT slices"});
    }
    // One frame: still refused, never a silent single slice without its geometry.
    editDicomField(dir / "enhanced.dcm", 0x0028, 0x0008, "IS", "1 ");
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"an enhanced multi-frame CT image", "1 frames"});
}

namespace {

// A disc's layout: DICOMDIR at the top, `slices` slices of series 1.2 in PT000000/ST000000/SE000000
// and two of series 3.4 in SE000001, file names without extension as on a disc.
void writeDiscLayout(const std::filesystem::path& top, int slices)
{
    const std::filesystem::path study = top / "PT000000" / "ST000000";
    std::filesystem::create_directories(study / "SE000000");
    std::filesystem::create_directories(study / "SE000001");
    ves::hostile::writeDicomDir(top / "DICOMDIR");
    for (int s = 0; s < slices; ++s)
        writeDicomSlice(study / "SE000000" / ("IM00000" + std::to_string(s)), 2.0 * s, s, "1.2");
    for (int s = 0; s < 2; ++s)
        writeDicomSlice(study / "SE000001" / ("IM00000" + std::to_string(s)), 2.0 * s, s, "3.4");
}

} // namespace

TEST(Dicom, DiscLayoutWithDicomDirIsSearchedAndTheLargestSeriesRead)
{
    TempDir top, flat;
    writeDiscLayout(top.path(), 4);
    for (int s = 0; s < 4; ++s)
        writeDicomSlice(flat / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.2");
    Diagnostics dFlat;
    const Volume reference = loadVolume(flat.path(), dFlat);
    for (const std::filesystem::path& given : {top.path(), top / "DICOMDIR"}) {
        SCOPED_TRACE(given.string());
        Diagnostics d;
        const Volume v = loadVolume(given, d);
        EXPECT_TRUE(v.grid.sameGridAs(reference.grid, 1e-9));
        EXPECT_EQ(v.values, reference.values);
        EXPECT_TRUE(anyWarningHas(d, {"2 series", "the largest (4 slices, UID 1.2)", "SE000001"})) << allWarnings(d);
    }
    // Slices deeper than the search goes are not found, and the message says how far it looked.
    TempDir deep;
    const std::filesystem::path far = deep / "a" / "b" / "c" / "d" / "e";
    std::filesystem::create_directories(far);
    ves::hostile::writeDicomDir(deep / "DICOMDIR");
    writeDicomSlice(far / "IM000000", 0.0, 0, "1.2");
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(deep.path(), d); }, {"no DICOM image files found", "4 levels down"});
}

TEST(Dicom, SlicesWithoutPositionAreStackedByInstanceNumberWithAWarning)
{
    TempDir dir;
    const char* names[4] = {"c.dcm", "a.dcm", "d.dcm", "b.dcm"};
    for (int s = 0; s < 4; ++s) {
        const std::filesystem::path file = dir / names[s];
        writeDicomSlice(file, 5.0 * s, s, "1.2");
        editDicomField(file, 0x0020, 0x0032, "");
        editDicomField(file, 0x0018, 0x0088, "");
        editDicomField(file, 0x0018, 0x0050, "DS", "2.5 ");
    }
    {
        Diagnostics d;
        const Volume v = loadVolume(dir.path(), d);
        ASSERT_EQ(v.grid.dims, glm::ivec3(12, 8, 4));
        for (int s = 0; s < 4; ++s)
            EXPECT_FLOAT_EQ(v.at(5, 3, s), static_cast<float>(100 * s + 5)) << "in Instance Number order";
        EXPECT_NEAR(v.grid.spacingMm().x, 0.7, 1e-9);
        EXPECT_NEAR(v.grid.spacingMm().z, 2.5, 1e-9);
        EXPECT_TRUE(anyWarningHas(d, {"no Image Position (Patient) (0020,0032)", "geometry is unknown",
                                      "Instance Number order", "2.5 mm apart (from Slice Thickness"}))
            << allWarnings(d);
    }
    // Spacing Between Slices, where stated, wins over the thickness.
    for (const char* name : names)
        editDicomField(dir / name, 0x0018, 0x0088, "DS", "3 ");
    {
        Diagnostics d;
        EXPECT_NEAR(loadVolume(dir.path(), d).grid.spacingMm().z, 3.0, 1e-9);
        EXPECT_TRUE(anyWarningHas(d, {"3 mm apart (from Spacing Between Slices"})) << allWarnings(d);
    }
    // Without Instance Numbers either, the order is unknown.
    editDicomField(dir / "a.dcm", 0x0020, 0x0013, "");
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"a.dcm", "nor Instance Number (0020,0013)"});
}

TEST(Dicom, ASliceWithoutPositionAmongSlicesWithOneIsRefusedByName)
{
    TempDir dir;
    for (int s = 0; s < 4; ++s)
        writeDicomSlice(dir / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.2");
    editDicomField(dir / "s2.dcm", 0x0020, 0x0032, "");
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(dir.path(), d); },
                     {"s2.dcm", "no Image Position (Patient) (0020,0032) while 3 of the series' 4 slices have one"});
}

TEST(Dicom, ANamedFileReadsItsOwnSeriesAndTheFilesLeftOutAreNamed)
{
    TempDir dir;
    for (int s = 0; s < 3; ++s)
        writeDicomSlice(dir / ("a" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.1");
    for (int s = 0; s < 5; ++s)
        writeDicomSlice(dir / ("b" + std::to_string(s) + ".dcm"), 3.0 * s, s + 10, "2.2");
    ves::hostile::writeBytes(dir / "broken.dcm", std::string(300, '\x7f'));
    writeDicomSlice(dir / "photo.dcm", 0.0, 0, "3.3");
    makeColour(dir / "photo.dcm");
    {
        Diagnostics d;
        const Volume v = loadVolume(dir / "a1.dcm", d);
        ASSERT_EQ(v.grid.dims, glm::ivec3(12, 8, 3));
        for (int s = 0; s < 3; ++s)
            EXPECT_FLOAT_EQ(v.at(5, 3, s), static_cast<float>(100 * s + 5));
        EXPECT_NEAR(v.grid.spacingMm().z, 2.0, 1e-9);
        EXPECT_TRUE(anyWarningHas(d, {"2 series", "the one of a1.dcm (3 slices, UID 1.1)", "leaving out 5 files"}))
            << allWarnings(d);
        EXPECT_TRUE(anyWarningHas(d, {"left out 1 file", "broken.dcm"})) << allWarnings(d);
        EXPECT_TRUE(anyWarningHas(d, {"ignored 1 image file", "photo.dcm is a colour image"})) << allWarnings(d);
    }
    {
        Diagnostics d;
        EXPECT_EQ(loadVolume(dir.path(), d).grid.dims.z, 5) << "the folder: the largest series";
    }
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(dir / "broken.dcm", d); }, {"broken.dcm", "not a DICOM file GDCM can read"});
    expectThrowsWith([&] { loadVolume(dir / "photo.dcm", d); }, {"photo.dcm", "a colour image"});
}

TEST(Dicom, ADamagedSliceInTheMiddleOfTheSeriesIsRefusedNamingIt)
{
    TempDir dir;
    for (int s = 0; s < 5; ++s)
        writeDicomSlice(dir / ("s" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.1");
    ves::hostile::writeBytes(dir / "s2.dcm", std::string(300, '\x7f'));
    Diagnostics d;
    expectThrowsWith([&] { loadVolume(dir / "s0.dcm", d); },
                     {"missing slices", "s2.dcm could not be read (damaged, or not DICOM)"});
}

TEST(Dicom, ReadingASeriesTurnsGdcmTracesOff)
{
    // GDCM prints its notices and errors to stderr unless told not to; the reader tells it, so that
    // only our messages reach the user (DicomCorpus.GdcmNoticesDoNotReachStderr checks the output
    // on files GDCM complains about).
    TempDir dir;
    writeDicomSlice(dir / "s.dcm", 0.0, 0, "1.1");
    Diagnostics d;
    (void)loadVolume(dir.path(), d);
    EXPECT_FALSE(gdcm::Trace::GetDebugFlag());
    EXPECT_FALSE(gdcm::Trace::GetWarningFlag());
    EXPECT_FALSE(gdcm::Trace::GetErrorFlag());
}
