#include "HostileFiles.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTrace.h>
#include <gdcmWriter.h>

namespace ves::hostile {

NiftiBytes::NiftiBytes(glm::ivec3 dims, std::int16_t datatype, std::int16_t bitpix)
{
    set<std::int32_t>(0, 348);
    set<std::int16_t>(40, 3);
    set<std::int16_t>(42, static_cast<std::int16_t>(dims.x));
    set<std::int16_t>(44, static_cast<std::int16_t>(dims.y));
    set<std::int16_t>(46, static_cast<std::int16_t>(dims.z));
    for (int d = 4; d < 8; ++d)
        set<std::int16_t>(40 + 2 * static_cast<std::size_t>(d), 1);
    set<std::int16_t>(70, datatype);
    set<std::int16_t>(72, bitpix);
    for (int d = 0; d < 4; ++d)
        set<float>(76 + 4 * static_cast<std::size_t>(d), 1.0f);
    set<float>(108, 352.0f);
    std::memcpy(bytes.data() + 344, "n+1\0", 4);
}

void NiftiBytes::write(const std::filesystem::path& path, std::size_t dataBytes) const
{
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    const std::vector<char> zeros(dataBytes, 0);
    out.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
}

void writeBytes(const std::filesystem::path& path, const std::string& bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

void writeNrrdLabels(const std::filesystem::path& path, glm::ivec3 dims, const glm::dmat4& voxelToWorld,
                     const std::vector<std::uint16_t>& values, const std::vector<std::string>& keyValues, int layers)
{
    const auto number = [](double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v + 0.0);
        return std::string(buf);
    };
    // RAS to LPS: x and y change sign.
    const auto lps = [&](const glm::dvec4& v) {
        return "(" + number(-v.x) + "," + number(-v.y) + "," + number(v.z) + ")";
    };
    std::ostringstream header;
    header << "NRRD0004\ntype: unsigned short\n";
    if (layers > 1)
        header << "dimension: 4\nspace: left-posterior-superior\nsizes: " << layers << " " << dims.x << " " << dims.y
               << " " << dims.z << "\nspace directions: none " << lps(voxelToWorld[0]) << " " << lps(voxelToWorld[1])
               << " " << lps(voxelToWorld[2]) << "\nkinds: list domain domain domain\n";
    else
        header << "dimension: 3\nspace: left-posterior-superior\nsizes: " << dims.x << " " << dims.y << " " << dims.z
               << "\nspace directions: " << lps(voxelToWorld[0]) << " " << lps(voxelToWorld[1]) << " "
               << lps(voxelToWorld[2]) << "\nkinds: domain domain domain\n";
    header << "endian: little\nencoding: raw\nspace origin: " << lps(voxelToWorld[3]) << "\n";
    for (const std::string& line : keyValues)
        header << line << "\n";
    header << "\n";
    std::ofstream out(path, std::ios::binary);
    out << header.str();
    for (int l = 0; l < std::max(layers, 1); ++l)
        out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * 2));
    if (!out)
        throw std::runtime_error("could not write " + path.string());
}

void writeDicomSlice(const std::filesystem::path& path, double zMm, int slice, const std::string& seriesUid,
                     unsigned columns, const double* rowDir, glm::dvec2 xyMm)
{
    gdcm::Trace::WarningOff(); // GDCM warns about the defaults it fills in for these minimal slices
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
    const double origin[3] = {xyMm.x, xyMm.y, zMm};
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
    gdcm::Attribute<0x0020, 0x0013> instance;
    instance.SetValue(slice + 1);
    ds.Replace(instance.GetAsDataElement());
    writer.SetFileName(path.string().c_str());
    if (!writer.Write())
        throw std::runtime_error("GDCM could not write " + path.string());
}

void writeEnhancedCt(const std::filesystem::path& path, unsigned frames)
{
    gdcm::Trace::WarningOff();
    gdcm::ImageWriter writer;
    gdcm::Image& image = writer.GetImage();
    image.SetNumberOfDimensions(3);
    image.SetDimension(0, 12);
    image.SetDimension(1, 8);
    image.SetDimension(2, frames);
    image.SetPixelFormat(gdcm::PixelFormat::INT16);
    image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    image.SetSpacing(0, 0.7);
    image.SetSpacing(1, 0.9);
    image.SetSpacing(2, 2.0);
    const double origin[3] = {-20.0, 30.0, 0.0};
    image.SetOrigin(origin);
    const double axial[6] = {1, 0, 0, 0, 1, 0};
    image.SetDirectionCosines(axial);
    image.SetIntercept(-1024.0);
    image.SetSlope(1.0);
    std::vector<std::int16_t> pixels(12u * 8u * frames);
    for (std::size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = static_cast<std::int16_t>(1024 + 100 * static_cast<int>(i / 96) + static_cast<int>(i % 12));
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), static_cast<std::uint32_t>(pixels.size() * 2));
    image.SetDataElement(pixelData);
    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    gdcm::Attribute<0x0008, 0x0016> sopClass;
    sopClass.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::EnhancedCTImageStorage));
    ds.Replace(sopClass.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x000e> series;
    series.SetValue("1.2.826.0.1.3680043.2.1125.7");
    ds.Replace(series.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0060> modality;
    modality.SetValue("CT");
    ds.Replace(modality.GetAsDataElement());
    writer.SetFileName(path.string().c_str());
    if (!writer.Write())
        throw std::runtime_error("GDCM could not write " + path.string());
}

void writeDicomDir(const std::filesystem::path& path)
{
    gdcm::Writer writer;
    gdcm::File& file = writer.GetFile();
    gdcm::DataSet& ds = file.GetDataSet();
    gdcm::Attribute<0x0004, 0x1130> fileSetId;
    fileSetId.SetValue("VESALIUS");
    ds.Replace(fileSetId.GetAsDataElement());
    gdcm::Attribute<0x0004, 0x1200> firstRecord;
    firstRecord.SetValue(0);
    ds.Replace(firstRecord.GetAsDataElement());
    gdcm::Attribute<0x0004, 0x1202> lastRecord;
    lastRecord.SetValue(0);
    ds.Replace(lastRecord.GetAsDataElement());
    gdcm::Attribute<0x0004, 0x1212> consistency;
    consistency.SetValue(0);
    ds.Replace(consistency.GetAsDataElement());
    gdcm::DataElement records(gdcm::Tag(0x0004, 0x1220));
    records.SetVR(gdcm::VR::SQ);
    gdcm::SmartPointer<gdcm::SequenceOfItems> items = new gdcm::SequenceOfItems;
    items->SetLengthToUndefined();
    records.SetValue(*items);
    records.SetVLToUndefined();
    ds.Replace(records);
    gdcm::FileMetaInformation& meta = file.GetHeader();
    meta.SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::Attribute<0x0002, 0x0002> mediaClass;
    mediaClass.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::MediaStorageDirectoryStorage));
    meta.Replace(mediaClass.GetAsDataElement());
    gdcm::Attribute<0x0002, 0x0003> mediaInstance;
    mediaInstance.SetValue("1.2.826.0.1.3680043.2.1125.8");
    meta.Replace(mediaInstance.GetAsDataElement());
    writer.SetFileName(path.string().c_str());
    if (!writer.Write())
        throw std::runtime_error("GDCM could not write " + path.string());
}

void editDicomField(const std::filesystem::path& path, std::uint16_t group, std::uint16_t element,
                    const std::string& vr, const std::string& value)
{
    gdcm::Reader reader;
    reader.SetFileName(path.string().c_str());
    if (!reader.Read())
        throw std::runtime_error("GDCM could not read " + path.string());
    gdcm::File& file = reader.GetFile();
    gdcm::DataSet& ds = file.GetDataSet();
    const gdcm::Tag tag(group, element);
    if (vr.empty()) {
        ds.Remove(tag);
    } else {
        const gdcm::VR::VRType type = gdcm::VR::GetVRType(vr.c_str());
        if (type == gdcm::VR::INVALID || type == gdcm::VR::VR_END)
            throw std::logic_error("editDicomField: unknown VR " + vr);
        gdcm::DataElement de(tag);
        de.SetVR(type);
        de.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
        ds.Replace(de);
    }
    gdcm::Writer writer;
    writer.SetFile(file);
    writer.SetFileName(path.string().c_str());
    writer.CheckFileMetaInformationOff(); // keep the header as it is: the edit is the test
    if (!writer.Write())
        throw std::runtime_error("GDCM could not write " + path.string());
}

std::string usBytes(std::uint16_t value)
{
    return std::string{static_cast<char>(value & 0xff), static_cast<char>(value >> 8)};
}

} // namespace ves::hostile
