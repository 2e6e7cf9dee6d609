// DICOM series through GDCM: slices written here with GDCM, shuffled on disk, read back sorted by
// position with spacing from positions and the rescale applied; broken series are rejected.
#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmUIDGenerator.h>

#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/VolumeIO.hpp"

using namespace ves;
using namespace ves::test;

namespace {

// Writes one 12 x 8 int16 slice at z = zMm (LPS) whose stored values are 100 * slice + column;
// the rescale intercept is -1024.
void writeSlice(const std::filesystem::path& path, double zMm, int slice, const std::string& seriesUid,
                unsigned columns = 12, const double* rowDir = nullptr)
{
    gdcm::ImageWriter writer;
    gdcm::Image& image = writer.GetImage();
    image.SetNumberOfDimensions(2);
    image.SetDimension(0, columns);
    image.SetDimension(1, 8);
    image.SetPixelFormat(gdcm::PixelFormat::INT16);
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    image.SetSpacing(0, 0.7); // between columns
    image.SetSpacing(1, 0.9); // between rows
    image.SetSpacing(2, 1.0);
    const double origin[3] = {-20.0, 30.0, zMm};
    image.SetOrigin(origin);
    image.SetOrigin(2, zMm); // SetOrigin(double*) keeps only NumberOfDimensions entries
    const double defaultDir[6] = {1, 0, 0, 0, 1, 0};
    image.SetDirectionCosines(rowDir ? rowDir : defaultDir);
    image.SetIntercept(-1024.0);
    image.SetSlope(1.0);
    std::vector<std::int16_t> pixels(columns * 8);
    for (unsigned r = 0; r < 8; ++r)
        for (unsigned c = 0; c < columns; ++c)
            pixels[r * columns + c] = static_cast<std::int16_t>(100 * slice + static_cast<int>(c) + 1024);
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), static_cast<std::uint32_t>(pixels.size() * 2));
    image.SetDataElement(pixelData);
    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    gdcm::Attribute<0x0020, 0x000e> series;
    series.SetValue(seriesUid);
    ds.Replace(series.GetAsDataElement());
    // Geometry written explicitly, as scanners do, whatever GDCM's defaults for the SOP class.
    gdcm::Attribute<0x0008, 0x0016> sopClass;
    sopClass.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage));
    ds.Replace(sopClass.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x0032> position;
    position.SetValues(origin, 3);
    ds.Replace(position.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x0037> orientation;
    orientation.SetValues(rowDir ? rowDir : defaultDir, 6);
    ds.Replace(orientation.GetAsDataElement());
    const double pixelSpacing[2] = {0.9, 0.7}; // between rows, between columns
    gdcm::Attribute<0x0028, 0x0030> spacing;
    spacing.SetValues(pixelSpacing, 2);
    ds.Replace(spacing.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0060> modality;
    modality.SetValue("CT");
    ds.Replace(modality.GetAsDataElement());
    writer.SetFileName(path.string().c_str());
    ASSERT_TRUE(writer.Write()) << path;
}

} // namespace

TEST(Dicom, SeriesIsSortedByPositionWithSpacingFromPositionsAndRescale)
{
    TempDir dir;
    // Files named in an order unrelated to position.
    const double z[4] = {10.0, 12.5, 15.0, 17.5};
    const char* names[4] = {"c.dcm", "a.dcm", "d.dcm", "b.dcm"};
    for (int s = 0; s < 4; ++s)
        writeSlice(dir / names[s], z[s], s, "1.2.3.4");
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
        writeSlice(dir / ("a" + std::to_string(s) + ".dcm"), 2.0 * s, s, "1.1");
    writeSlice(dir / "other.dcm", 0.0, 0, "9.9");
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
        writeSlice(dir / "a.dcm", 0.0, 0, "1");
        writeSlice(dir / "b.dcm", 0.0, 1, "1");
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"duplicate slice"});
    }
    {
        TempDir dir;
        for (double z : {0.0, 2.0, 4.0, 8.0, 10.0})
            writeSlice(dir / ("s" + std::to_string(static_cast<int>(z)) + ".dcm"), z, 0, "1");
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"missing slices"});
    }
    {
        TempDir dir;
        writeSlice(dir / "a.dcm", 0.0, 0, "1");
        writeSlice(dir / "b.dcm", 2.0, 1, "1", 16);
        Diagnostics d;
        expectThrowsWith([&] { loadVolume(dir.path(), d); }, {"pixels"});
    }
    {
        TempDir dir;
        const double tilted[6] = {1, 0, 0, 0, 0.8, 0.6};
        writeSlice(dir / "a.dcm", 0.0, 0, "1");
        writeSlice(dir / "b.dcm", 2.0, 1, "1", 12, tilted);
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
