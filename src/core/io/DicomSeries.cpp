#include "core/io/DicomSeries.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>

#include "core/io/DicomFileCheck.hpp"
#include "core/io/HeaderValidation.hpp"

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

struct SliceInfo {
    fs::path file;
    std::string seriesUid;
    glm::dvec3 position{0.0};
    glm::dvec3 rowDir{1, 0, 0}, colDir{0, 1, 0};
    unsigned rows = 0, columns = 0;
    double rowSpacing = 1.0, columnSpacing = 1.0; // mm between rows, between columns
};

std::string stringOf(const gdcm::DataSet& ds, const gdcm::Tag& tag)
{
    if (!ds.FindDataElement(tag))
        return {};
    const gdcm::DataElement& de = ds.GetDataElement(tag);
    if (de.IsEmpty() || !de.GetByteValue())
        return {};
    std::string s(de.GetByteValue()->GetPointer(), de.GetByteValue()->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0'))
        s.pop_back();
    return s;
}

std::vector<double> numbersOf(const std::string& s)
{
    std::vector<double> out;
    std::string t = s;
    std::replace(t.begin(), t.end(), '\\', ' ');
    std::istringstream in(t);
    in.imbue(std::locale::classic());
    double v;
    while (in >> v)
        out.push_back(v);
    return out;
}

enum class FileRead {
    NotDicom, // GDCM could not parse it: another format, or damaged beyond reading
    Refused,  // DICOM, but not a greyscale slice we read (verdict.refusal says why)
    Slice     // a slice; `info` filled in
};

// Reads the header (everything before Pixel Data) and decides what the file is before any GDCM
// image code sees it (core/io/DicomFileCheck.hpp).
FileRead readSliceInfo(const fs::path& file, SliceInfo& info, DicomFileVerdict& verdict)
{
    gdcm::Reader reader;
    reader.SetFileName(file.string().c_str());
    const bool complete = reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010));
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    if (!complete) {
        if (ds.IsEmpty())
            return FileRead::NotDicom;
        // Part of it parsed: say what it is, and that the rest is damaged.
        verdict = checkDicomFile(reader.GetFile());
        verdict.refusal = verdict.kind + " that GDCM could not read to the end (a truncated or damaged file)";
        return FileRead::Refused;
    }
    verdict = checkDicomFile(reader.GetFile());
    if (verdict.refusal)
        return FileRead::Refused;
    info.file = file;
    info.seriesUid = stringOf(ds, gdcm::Tag(0x0020, 0x000e));
    const auto ipp = numbersOf(stringOf(ds, gdcm::Tag(0x0020, 0x0032)));
    const auto iop = numbersOf(stringOf(ds, gdcm::Tag(0x0020, 0x0037)));
    const auto spacing = numbersOf(stringOf(ds, gdcm::Tag(0x0028, 0x0030)));
    if (ipp.size() == 3)
        info.position = {ipp[0], ipp[1], ipp[2]};
    if (iop.size() == 6) {
        info.rowDir = glm::normalize(glm::dvec3(iop[0], iop[1], iop[2]));
        info.colDir = glm::normalize(glm::dvec3(iop[3], iop[4], iop[5]));
    }
    if (spacing.size() == 2 && spacing[0] > 0 && spacing[1] > 0) {
        info.rowSpacing = spacing[0];
        info.columnSpacing = spacing[1];
    }
    // checkDicomFile made sure both are present, US of one value and above 0.
    gdcm::Attribute<0x0028, 0x0010> rows;
    gdcm::Attribute<0x0028, 0x0011> columns;
    rows.SetFromDataElement(ds.GetDataElement(rows.GetTag()));
    columns.SetFromDataElement(ds.GetDataElement(columns.GetTag()));
    info.rows = rows.GetValue();
    info.columns = columns.GetValue();
    return FileRead::Slice;
}

// A DICOM file that is not a slice we read, and why.
struct RefusedFile {
    fs::path file;
    bool image = false; // it holds pixels (a colour photo, a dose grid, ...), not a plan or a report
    std::string reason;
};

} // namespace

DicomVolume readDicomSeries(const fs::path& input, Diagnostics& diagnostics, const LoadLimits& limits)
{
    std::error_code ec;
    const fs::path folder = fs::is_directory(input, ec) ? input : input.parent_path();
    const std::string where = folder.string();
    std::map<std::string, std::vector<SliceInfo>> series;
    std::vector<fs::path> entries;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file())
            entries.push_back(entry.path());
    if (ec)
        throw LoadError(where + ": cannot list the folder (" + ec.message() + ")");
    std::sort(entries.begin(), entries.end()); // the same "first" file in every message
    std::vector<RefusedFile> refused;
    std::vector<fs::path> notDicom;
    for (const fs::path& file : entries) {
        SliceInfo info;
        DicomFileVerdict verdict;
        switch (readSliceInfo(file, info, verdict)) {
        case FileRead::NotDicom:
            notDicom.push_back(file);
            break;
        case FileRead::Refused:
            refused.push_back({file, verdict.hasPixels, *verdict.refusal});
            break;
        case FileRead::Slice:
            series[info.seriesUid].push_back(std::move(info));
            break;
        }
    }
    // Images we cannot read are worth a word; plans, reports and directories beside a series are not.
    const auto refusedImage =
        std::find_if(refused.begin(), refused.end(), [](const RefusedFile& r) { return r.image; });
    if (series.empty() && !refused.empty()) {
        const RefusedFile& first = refusedImage != refused.end() ? *refusedImage : refused.front();
        if (entries.size() == 1)
            throw LoadError(first.file.string() + ": " + first.reason);
        throw LoadError(where + ": none of its " + std::to_string(entries.size()) +
                        " files is a slice of a greyscale image series; " + first.file.filename().string() + " is " +
                        first.reason);
    }
    if (series.empty())
        throw LoadError(where + ": no DICOM image files found among " + std::to_string(entries.size()) + " files" +
                        (notDicom.empty() ? std::string()
                                          : " (" + notDicom.front().filename().string() +
                                                " is not a DICOM file GDCM can read: another format, or damaged)") +
                        "; choose the folder that holds the slices of one series");
    if (refusedImage != refused.end()) {
        const auto images = std::count_if(refused.begin(), refused.end(), [](const RefusedFile& r) { return r.image; });
        diagnostics.warn(where + ": ignored " + std::to_string(images) + " image file" + (images == 1 ? "" : "s") +
                         " that Vesalius cannot read as slices; " + refusedImage->file.filename().string() + " is " +
                         refusedImage->reason);
    }
    auto chosen = std::max_element(series.begin(), series.end(),
                                   [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
    if (series.size() > 1)
        diagnostics.warn(where + ": the folder holds " + std::to_string(series.size()) +
                         " series; reading the largest (" + std::to_string(chosen->second.size()) + " slices, UID " +
                         chosen->first + ")");
    std::vector<SliceInfo>& slices = chosen->second;
    const SliceInfo& first = slices.front();
    const glm::dvec3 normal = glm::normalize(glm::cross(first.rowDir, first.colDir));
    for (const SliceInfo& s : slices) {
        if (s.rows != first.rows || s.columns != first.columns)
            throw LoadError(s.file.string() + ": slice is " + std::to_string(s.columns) + "x" + std::to_string(s.rows) +
                            " pixels but the series' other slices are " + std::to_string(first.columns) + "x" +
                            std::to_string(first.rows));
        if (glm::length(s.rowDir - first.rowDir) > 1e-3 || glm::length(s.colDir - first.colDir) > 1e-3)
            throw LoadError(s.file.string() + ": slice orientation differs from the rest of the series "
                                              "(non-parallel slices, e.g. a gantry-tilted or scout series)");
    }
    std::sort(slices.begin(), slices.end(), [&](const SliceInfo& a, const SliceInfo& b) {
        return glm::dot(a.position, normal) < glm::dot(b.position, normal);
    });
    std::vector<double> gaps;
    for (std::size_t i = 1; i < slices.size(); ++i) {
        const double gap = glm::dot(slices[i].position - slices[i - 1].position, normal);
        if (gap < 1e-4)
            throw LoadError(slices[i].file.string() + ": has the same slice position as " +
                            slices[i - 1].file.filename().string() + " (duplicate slice); remove one of them");
        gaps.push_back(gap);
    }
    double sliceSpacing = 1.0;
    if (!gaps.empty()) {
        std::vector<double> sorted = gaps;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
        sliceSpacing = sorted[sorted.size() / 2];
        for (std::size_t i = 0; i < gaps.size(); ++i)
            if (std::abs(gaps[i] - sliceSpacing) > 0.25 * sliceSpacing)
                throw LoadError(where + ": slice spacing jumps from " + std::to_string(sliceSpacing) + " mm to " +
                                std::to_string(gaps[i]) + " mm after " + slices[i].file.filename().string() +
                                " (missing slices?); the series must be complete");
    }
    DicomVolume out;
    out.grid.dims =
        glm::ivec3(static_cast<int>(first.columns), static_cast<int>(first.rows), static_cast<int>(slices.size()));
    const std::uint64_t count = checkedVoxelCount(out.grid.dims, limits, where);
    glm::dmat4 lps(1.0);
    lps[0] = glm::dvec4(first.rowDir * first.columnSpacing, 0.0);
    lps[1] = glm::dvec4(first.colDir * first.rowSpacing, 0.0);
    lps[2] = glm::dvec4(normal * sliceSpacing, 0.0);
    lps[3] = glm::dvec4(slices.front().position, 1.0);
    out.grid.voxelToWorld = lpsToRas(lps);
    out.values.resize(static_cast<std::size_t>(count));
    const std::size_t slicePixels = static_cast<std::size_t>(first.rows) * first.columns;
    for (std::size_t z = 0; z < slices.size(); ++z) {
        gdcm::ImageReader reader;
        reader.SetFileName(slices[z].file.string().c_str());
        if (!reader.Read())
            throw LoadError(slices[z].file.string() + ": GDCM could not read the pixel data (corrupt file?)");
        const gdcm::Image& image = reader.GetImage();
        const gdcm::PixelFormat& pf = image.GetPixelFormat();
        if (pf.GetSamplesPerPixel() != 1)
            throw LoadError(slices[z].file.string() +
                            ": colour images are not CT; only greyscale series are supported");
        std::vector<char> buffer(image.GetBufferLength());
        const std::size_t bytesPerPixel = pf.GetPixelSize();
        if (buffer.size() < slicePixels * bytesPerPixel)
            throw LoadError(slices[z].file.string() + ": the pixel data holds fewer than Rows x Columns pixels");
        if (!image.GetBuffer(buffer.data()))
            throw LoadError(slices[z].file.string() +
                            ": GDCM cannot decode the pixel data (damaged compressed data, or a codec it lacks)");
        const double slope = image.GetSlope(), intercept = image.GetIntercept();
        float* dst = out.values.data() + z * slicePixels;
        const auto convert = [&](auto* src) {
            for (std::size_t i = 0; i < slicePixels; ++i)
                dst[i] = static_cast<float>(static_cast<double>(src[i]) * slope + intercept);
        };
        switch (pf.GetScalarType()) {
        case gdcm::PixelFormat::UINT8:
            convert(reinterpret_cast<const std::uint8_t*>(buffer.data()));
            break;
        case gdcm::PixelFormat::INT8:
            convert(reinterpret_cast<const std::int8_t*>(buffer.data()));
            break;
        case gdcm::PixelFormat::UINT16:
            convert(reinterpret_cast<const std::uint16_t*>(buffer.data()));
            break;
        case gdcm::PixelFormat::INT16:
            convert(reinterpret_cast<const std::int16_t*>(buffer.data()));
            break;
        case gdcm::PixelFormat::UINT32:
            convert(reinterpret_cast<const std::uint32_t*>(buffer.data()));
            break;
        case gdcm::PixelFormat::INT32:
            convert(reinterpret_cast<const std::int32_t*>(buffer.data()));
            break;
        case gdcm::PixelFormat::FLOAT32:
            convert(reinterpret_cast<const float*>(buffer.data()));
            break;
        case gdcm::PixelFormat::FLOAT64:
            convert(reinterpret_cast<const double*>(buffer.data()));
            break;
        default:
            throw LoadError(slices[z].file.string() + ": unsupported pixel format " +
                            std::string(pf.GetScalarTypeAsString()));
        }
        if (z == 0)
            out.sourceType = pf.GetScalarType() == gdcm::PixelFormat::UINT16 ? ScalarType::UInt16 : ScalarType::Int16;
    }
    return out;
}

} // namespace ves::detail
