#include "core/io/DicomSeries.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>

#include "core/io/DicomFileCheck.hpp"
#include "core/io/HeaderValidation.hpp"
#include "core/util/Strings.hpp"

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

// How far below the chosen folder the reader looks for slices when it looks at all (a DICOMDIR
// beside them, or no slice in the folder itself): a disc's PT*/ST*/SE* folders are 3 levels deep.
constexpr int kMaxSearchDepth = 4;
// At most this many files are examined in one search, so that choosing a home folder by mistake
// ends in a message rather than an hour of reading headers.
constexpr std::size_t kMaxSearchFiles = 20000;

struct SliceInfo {
    fs::path file;
    std::string seriesUid;
    bool hasPosition = false;    // Image Position (Patient) present, 3 values
    bool hasOrientation = false; // Image Orientation (Patient) present, 6 values
    glm::dvec3 position{0.0};    // LPS mm of the centre of the first pixel
    glm::dvec3 rowDir{1, 0, 0}, colDir{0, 1, 0};
    std::optional<long> instanceNumber;
    double sliceThicknessMm = 0.0;       // 0 when absent
    double spacingBetweenSlicesMm = 0.0; // 0 when absent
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

// A number for messages: up to 4 significant digits, no trailing zeros ("2.5", "0.7").
std::string numberText(double v, int precision = 4)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << std::setprecision(precision) << v;
    return out.str();
}

// GDCM reports through gdcm::Trace, to std::cerr unless told otherwise. Its notices ("Encapsulated
// stream has more bits actually stored on disk") are about files it reads anyway, and its errors
// are followed by a failed read that gets our own message naming the file; neither belongs on the
// user's terminal. Turned off once, for the whole process (the flags are global in GDCM).
void silenceGdcm()
{
    static std::once_flag once;
    std::call_once(once, [] {
        gdcm::Trace::DebugOff();
        gdcm::Trace::WarningOff();
        gdcm::Trace::ErrorOff();
    });
}

enum class FileRead {
    NotDicom, // GDCM could not parse it: another format, or damaged beyond reading
    Refused,  // DICOM, but not a greyscale slice we read (verdict.refusal says why)
    Slice     // a slice; `info` filled in
};

// Reads the header (everything before Pixel Data) and decides what the file is before any GDCM
// image code sees it (core/io/DicomFileCheck.hpp). `seriesUid` gets the file's Series Instance UID
// whenever the part that parsed holds one, also for a refused file.
FileRead readSliceInfo(const fs::path& file, SliceInfo& info, DicomFileVerdict& verdict, std::string& seriesUid)
{
    gdcm::Reader reader;
    reader.SetFileName(file.string().c_str());
    const bool complete = reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010));
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    seriesUid = stringOf(ds, gdcm::Tag(0x0020, 0x000e));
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
    info.seriesUid = seriesUid;
    const auto ipp = numbersOf(stringOf(ds, gdcm::Tag(0x0020, 0x0032)));
    const auto iop = numbersOf(stringOf(ds, gdcm::Tag(0x0020, 0x0037)));
    const auto spacing = numbersOf(stringOf(ds, gdcm::Tag(0x0028, 0x0030)));
    if (ipp.size() == 3 && std::isfinite(ipp[0]) && std::isfinite(ipp[1]) && std::isfinite(ipp[2])) {
        info.position = {ipp[0], ipp[1], ipp[2]};
        info.hasPosition = true;
    }
    if (iop.size() == 6) {
        const glm::dvec3 row(iop[0], iop[1], iop[2]), col(iop[3], iop[4], iop[5]);
        const double cross = glm::length(glm::cross(row, col));
        if (std::isfinite(cross) && cross > 1e-3 * glm::length(row) * glm::length(col)) {
            info.rowDir = glm::normalize(row);
            info.colDir = glm::normalize(col);
            info.hasOrientation = true;
        }
    }
    if (spacing.size() == 2 && spacing[0] > 0 && spacing[1] > 0 && std::isfinite(spacing[0]) &&
        std::isfinite(spacing[1])) {
        info.rowSpacing = spacing[0];
        info.columnSpacing = spacing[1];
    }
    const std::string instance = trimmedString(stringOf(ds, gdcm::Tag(0x0020, 0x0013)));
    if (const auto n = numbersOf(instance); n.size() == 1 && n[0] == std::floor(n[0]) && std::abs(n[0]) < 1e9)
        info.instanceNumber = static_cast<long>(n[0]);
    if (const auto t = numbersOf(stringOf(ds, gdcm::Tag(0x0018, 0x0050))); t.size() == 1 && t[0] > 0 && t[0] < 1e4)
        info.sliceThicknessMm = t[0];
    if (const auto t = numbersOf(stringOf(ds, gdcm::Tag(0x0018, 0x0088))); t.size() == 1 && t[0] > 0 && t[0] < 1e4)
        info.spacingBetweenSlicesMm = t[0];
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
    std::string seriesUid; // empty when the file states none
};

bool isDicomDirName(const fs::path& file)
{
    return toLowerAscii(file.filename().string()) == "dicomdir";
}

// A file GDCM could not parse that was probably meant to be DICOM, so that leaving it out is worth
// a word: a DICOM-like name (.dcm, .dicom, .ima, no extension, a numeric extension as in UID-named
// files) or the "DICM" preamble marker. A readme or a thumbnail beside a series is not.
bool looksLikeDicom(const fs::path& file)
{
    const std::string ext = toLowerAscii(file.extension().string());
    if (ext.empty() || ext == ".dcm" || ext == ".dicom" || ext == ".dic" || ext == ".ima" ||
        std::all_of(ext.begin() + 1, ext.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return true;
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.seekg(128);
    return in.read(magic, 4) && std::string_view(magic, 4) == "DICM";
}

// What a search found: each file examined falls in exactly one of the lists.
struct Scan {
    std::size_t files = 0;
    std::map<std::string, std::vector<SliceInfo>> series;
    std::vector<RefusedFile> refused;
    std::vector<fs::path> notDicom;

    void add(const fs::path& file)
    {
        ++files;
        SliceInfo info;
        DicomFileVerdict verdict;
        std::string uid;
        switch (readSliceInfo(file, info, verdict, uid)) {
        case FileRead::NotDicom:
            notDicom.push_back(file);
            break;
        case FileRead::Refused:
            refused.push_back({file, verdict.hasPixels, *verdict.refusal, uid});
            break;
        case FileRead::Slice:
            series[info.seriesUid].push_back(std::move(info));
            break;
        }
    }
};

// Regular files directly in `folder`, sorted (the same "first" file in every message).
std::vector<fs::path> filesIn(const fs::path& folder, const std::string& where)
{
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_regular_file(ec))
            files.push_back(entry.path());
    if (ec)
        throw LoadError(where + ": cannot list the folder (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    return files;
}

bool hasSubfolder(const fs::path& folder)
{
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
        if (entry.is_directory(ec))
            return true;
    return false;
}

// Regular files in the subfolders of `folder` (not in `folder` itself), at most kMaxSearchDepth
// levels down and kMaxSearchFiles in all, sorted; `truncated` set when there were more.
std::vector<fs::path> filesBelow(const fs::path& folder, bool& truncated)
{
    std::error_code ec;
    std::vector<fs::path> files;
    truncated = false;
    auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (it.depth() >= kMaxSearchDepth - 1 && it->is_directory(ec))
            it.disable_recursion_pending();
        if (it.depth() == 0 || !it->is_regular_file(ec))
            continue;
        if (files.size() == kMaxSearchFiles) {
            truncated = true;
            break;
        }
        files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string plural(std::size_t n, const std::string& noun)
{
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// Where a file is, for messages about a search of `folder` and its subfolders: its path below it.
std::string shortName(const fs::path& file, const fs::path& folder)
{
    const fs::path relative = file.lexically_relative(folder);
    return relative.empty() || *relative.begin() == ".." ? file.filename().string() : relative.generic_string();
}

// The grid of the slices (sorted on return): voxel axes in LPS mm and the first voxel's centre.
struct SliceGeometry {
    glm::dmat4 voxelToLps{1.0};
};

// Slices that all state Image Position (Patient): sorted along the slice normal, spacing and the
// slice step from those positions. A step with an in-plane part (a gantry tilt) is kept as a
// sheared third axis so that every slice lies at its stated position.
SliceGeometry geometryFromPositions(std::vector<SliceInfo>& slices, const std::string& where,
                                    const std::vector<fs::path>& unreadable, const fs::path& folder,
                                    Diagnostics& diagnostics)
{
    const SliceInfo& first = slices.front();
    const glm::dvec3 normal = glm::normalize(glm::cross(first.rowDir, first.colDir));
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
    SliceGeometry out;
    out.voxelToLps[0] = glm::dvec4(first.rowDir * first.columnSpacing, 0.0);
    out.voxelToLps[1] = glm::dvec4(first.colDir * first.rowSpacing, 0.0);
    out.voxelToLps[2] = glm::dvec4(normal * 1.0, 0.0);
    out.voxelToLps[3] = glm::dvec4(slices.front().position, 1.0);
    if (gaps.empty())
        return out;
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double medianGap = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < gaps.size(); ++i)
        if (std::abs(gaps[i] - medianGap) > 0.25 * medianGap) {
            std::string hint;
            if (!unreadable.empty())
                hint = "; " + shortName(unreadable.front(), folder) +
                       " could not be read (damaged, or not DICOM) and may be the missing slice: copy it again "
                       "from its source";
            throw LoadError(where + ": slice spacing jumps from " + numberText(medianGap) + " mm to " +
                            numberText(gaps[i]) + " mm after " + slices[i].file.filename().string() +
                            " (missing slices?); the series must be complete" + hint);
        }
    // The step from slice to slice: along the normal (the spacing) and within the slice plane (the
    // shear of a gantry tilt). Every step must match the mean one to a quarter pixel in-plane.
    const double n = static_cast<double>(slices.size() - 1);
    const glm::dvec3 step = (slices.back().position - slices.front().position) / n;
    const double along = glm::dot(step, normal);
    const glm::dvec3 inPlane = step - along * normal;
    const double pixelMm = std::min(first.rowSpacing, first.columnSpacing);
    for (std::size_t i = 1; i < slices.size(); ++i) {
        const glm::dvec3 d = slices[i].position - slices[i - 1].position;
        const glm::dvec3 offset = d - glm::dot(d, normal) * normal - inPlane;
        if (glm::length(offset) > 0.25 * pixelMm)
            throw LoadError(slices[i].file.string() + ": its Image Position (Patient) is " +
                            numberText(glm::length(offset)) + " mm off, within the slice plane, from where the step " +
                            "between the series' other slices puts it (after " +
                            slices[i - 1].file.filename().string() +
                            "); the slices do not form a regular grid, so Vesalius cannot stack them");
    }
    // A shift over the whole series under a twentieth of a pixel is rounding in the positions: the
    // grid stays orthogonal. Anything more is a gantry tilt, kept as recorded.
    const bool sheared = glm::length(inPlane) * n > 0.05 * pixelMm;
    out.voxelToLps[2] = glm::dvec4(sheared ? step : normal * along, 0.0);
    if (sheared) {
        const double tiltDegrees = std::atan2(glm::length(inPlane), along) * 180.0 / std::numbers::pi;
        std::ostringstream text;
        text.imbue(std::locale::classic());
        text << std::fixed << std::setprecision(tiltDegrees >= 0.1 ? 1 : 2) << tiltDegrees;
        diagnostics.warn(where + ": the series was acquired with a gantry tilt of " + text.str() +
                         " degrees; the slices are placed as sheared (as recorded), each at its Image Position "
                         "(Patient), so the volume is a slanted box");
    }
    return out;
}

// Slices none of which states Image Position (Patient): stacked in Instance Number order at the
// Spacing Between Slices or Slice Thickness they state (else 1 mm), at an assumed position.
SliceGeometry geometryFromInstanceNumbers(std::vector<SliceInfo>& slices, const std::string& where,
                                          Diagnostics& diagnostics)
{
    const SliceInfo& first = slices.front();
    if (slices.size() > 1) {
        for (const SliceInfo& s : slices)
            if (!s.instanceNumber)
                throw LoadError(s.file.string() +
                                ": has neither Image Position (Patient) (0020,0032) nor Instance Number (0020,0013), "
                                "so its place in the series is unknown; export the series again with its geometry");
        std::sort(slices.begin(), slices.end(),
                  [](const SliceInfo& a, const SliceInfo& b) { return *a.instanceNumber < *b.instanceNumber; });
        for (std::size_t i = 1; i < slices.size(); ++i)
            if (*slices[i].instanceNumber == *slices[i - 1].instanceNumber)
                throw LoadError(slices[i].file.string() + ": has the same Instance Number (" +
                                std::to_string(*slices[i].instanceNumber) + ") as " +
                                slices[i - 1].file.filename().string() +
                                ", and neither states Image Position (Patient) (0020,0032), so their order is "
                                "unknown; remove the duplicate or export the series again with its geometry");
    }
    double spacing = 1.0;
    std::string source = "assumed, as no slice states Spacing Between Slices or Slice Thickness";
    if (first.spacingBetweenSlicesMm > 0) {
        spacing = first.spacingBetweenSlicesMm;
        source = "from Spacing Between Slices (0018,0088)";
    } else if (first.sliceThicknessMm > 0) {
        spacing = first.sliceThicknessMm;
        source = "from Slice Thickness (0018,0050)";
    }
    const glm::dvec3 normal = glm::normalize(glm::cross(first.rowDir, first.colDir));
    SliceGeometry out;
    out.voxelToLps[0] = glm::dvec4(first.rowDir * first.columnSpacing, 0.0);
    out.voxelToLps[1] = glm::dvec4(first.colDir * first.rowSpacing, 0.0);
    out.voxelToLps[2] = glm::dvec4(normal * spacing, 0.0);
    out.voxelToLps[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    if (slices.size() == 1)
        diagnostics.warn(first.file.string() +
                         ": the slice has no Image Position (Patient) (0020,0032); the geometry is unknown, so it "
                         "is placed at an assumed position (the origin)");
    else
        diagnostics.warn(where + ": the slices have no Image Position (Patient) (0020,0032); the geometry is " +
                         "unknown, so they are stacked in Instance Number order, " + numberText(spacing) +
                         " mm apart (" + source + "), at an assumed position: distances along the stack and the " +
                         "placement may be wrong");
    return out;
}

// Reads the pixels of the sorted slices into `out.values`, rescaled.
void readPixels(const std::vector<SliceInfo>& slices, DicomVolume& out)
{
    const SliceInfo& first = slices.front();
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
}

} // namespace

DicomVolume readDicomSeries(const fs::path& input, Diagnostics& diagnostics, const LoadLimits& limits)
{
    silenceGdcm();
    std::error_code ec;
    const bool folderGiven = fs::is_directory(input, ec);
    const bool dicomDirGiven = !folderGiven && isDicomDirName(input);
    fs::path folder = folderGiven ? input : input.parent_path();
    if (folder.empty())
        folder = ".";
    // The file the user named (not a DICOMDIR): its series is the one read.
    const std::optional<fs::path> named =
        folderGiven || dicomDirGiven ? std::nullopt : std::optional<fs::path>(folder / input.filename());
    const std::string where = folder.string();

    const std::vector<fs::path> direct = filesIn(folder, where);
    Scan scan;
    bool dicomDirBeside = dicomDirGiven;
    for (const fs::path& file : direct) {
        if (isDicomDirName(file)) {
            dicomDirBeside = true; // an index: the images are in the subfolders it lists
            continue;
        }
        scan.add(file);
    }
    // A disc's layout (a DICOMDIR, the slices in PT*/ST*/SE* folders), or a folder holding only
    // folders: the search goes on below it. A folder of slices is read as it is.
    bool searchedBelow = false, truncated = false;
    if (!named && (dicomDirBeside || scan.series.empty()) && hasSubfolder(folder)) {
        searchedBelow = true;
        for (const fs::path& file : filesBelow(folder, truncated))
            if (!isDicomDirName(file))
                scan.add(file);
        if (truncated)
            diagnostics.warn(where + ": the folder and its subfolders hold more than " +
                             std::to_string(kMaxSearchFiles) + " files; only the first " +
                             std::to_string(kMaxSearchFiles) + " were examined. Choose the folder of one series");
    }
    const std::string searched =
        searchedBelow ? " in the folder and its subfolders (up to " + std::to_string(kMaxSearchDepth) + " levels down)"
                      : std::string();

    // The named file must be a slice itself; its problem is the one to report.
    if (named) {
        for (const RefusedFile& r : scan.refused)
            if (r.file == *named)
                throw LoadError(named->string() + ": " + r.reason);
        if (std::find(scan.notDicom.begin(), scan.notDicom.end(), *named) != scan.notDicom.end())
            throw LoadError(named->string() +
                            ": not a DICOM file GDCM can read (another format, or damaged); choose a slice of the "
                            "series or the folder that holds them");
    }
    // Images we cannot read are worth a word; plans, reports and directories beside a series are not.
    const auto refusedImage =
        std::find_if(scan.refused.begin(), scan.refused.end(), [](const RefusedFile& r) { return r.image; });
    if (scan.series.empty() && !scan.refused.empty()) {
        const RefusedFile& first = refusedImage != scan.refused.end() ? *refusedImage : scan.refused.front();
        if (scan.files == 1)
            throw LoadError(first.file.string() + ": " + first.reason);
        throw LoadError(where + ": none of its " + std::to_string(scan.files) + " files" + searched +
                        " is a slice of a greyscale image series; " + shortName(first.file, folder) + " is " +
                        first.reason);
    }
    if (scan.series.empty())
        throw LoadError(
            where + ": no DICOM image files found among " + std::to_string(scan.files) + " files" + searched +
            (scan.notDicom.empty() ? std::string()
                                   : " (" + shortName(scan.notDicom.front(), folder) +
                                         " is not a DICOM file GDCM can read: another format, or damaged)") +
            "; choose the folder that holds the slices of one series");

    // The series read: the named file's, else the one with the most slices.
    auto chosen = std::max_element(scan.series.begin(), scan.series.end(),
                                   [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
    if (named)
        for (auto it = scan.series.begin(); it != scan.series.end(); ++it)
            for (const SliceInfo& s : it->second)
                if (s.file == *named)
                    chosen = it;
    const std::string& chosenUid = chosen->first;

    // A file of the chosen series that cannot be read leaves a hole in it: no volume then.
    for (const RefusedFile& r : scan.refused)
        if (r.image && !chosenUid.empty() && r.seriesUid == chosenUid)
            throw LoadError(r.file.string() + ": " + r.reason + "; it is a slice of the series being read (UID " +
                            chosenUid + "), which has a gap without it. Copy the series again from its source");
    if (refusedImage != scan.refused.end()) {
        const auto images =
            std::count_if(scan.refused.begin(), scan.refused.end(), [](const RefusedFile& r) { return r.image; });
        diagnostics.warn(where + ": ignored " + plural(static_cast<std::size_t>(images), "image file") +
                         " that Vesalius cannot read as slices; " + shortName(refusedImage->file, folder) + " is " +
                         refusedImage->reason);
    }
    std::vector<fs::path> unreadable;
    for (const fs::path& file : scan.notDicom)
        if (looksLikeDicom(file))
            unreadable.push_back(file);
    if (scan.series.size() > 1) {
        std::size_t others = 0;
        std::string example;
        for (const auto& [uid, slices] : scan.series)
            if (uid != chosenUid) {
                others += slices.size();
                if (example.empty())
                    example = shortName(slices.front().file, folder);
            }
        const std::string which = named ? "the one of " + named->filename().string() : std::string("the largest");
        diagnostics.warn(where + ": the folder" +
                         (searchedBelow ? std::string(" and its subfolders hold ") : " holds ") +
                         std::to_string(scan.series.size()) + " series; reading " + which + " (" +
                         plural(chosen->second.size(), "slice") + ", UID " + chosenUid + ") and leaving out " +
                         plural(others, "file") + " of the others (such as " + example + ")");
    }
    std::vector<SliceInfo>& slices = chosen->second;

    const SliceInfo& first = slices.front();
    std::size_t withPosition = 0, withOrientation = 0;
    for (const SliceInfo& s : slices) {
        if (s.rows != first.rows || s.columns != first.columns)
            throw LoadError(s.file.string() + ": slice is " + std::to_string(s.columns) + "x" + std::to_string(s.rows) +
                            " pixels but the series' other slices are " + std::to_string(first.columns) + "x" +
                            std::to_string(first.rows));
        if (glm::length(s.rowDir - first.rowDir) > 1e-3 || glm::length(s.colDir - first.colDir) > 1e-3)
            throw LoadError(s.file.string() + ": slice orientation differs from the rest of the series "
                                              "(non-parallel slices, e.g. a scout or a series of several stacks)");
        withPosition += s.hasPosition;
        withOrientation += s.hasOrientation;
    }
    if (withPosition > 0 && withPosition < slices.size()) {
        const auto lacking =
            std::find_if(slices.begin(), slices.end(), [](const SliceInfo& s) { return !s.hasPosition; });
        throw LoadError(lacking->file.string() + ": the slice has no Image Position (Patient) (0020,0032) while " +
                        std::to_string(withPosition) + " of the series' " + std::to_string(slices.size()) +
                        " slices have one, so where it lies is unknown; remove it or export the series again");
    }
    if (withOrientation == 0 && withPosition > 0)
        diagnostics.warn(where + ": the slices have no Image Orientation (Patient) (0020,0037); they are assumed " +
                         "to be axial, rows running left to right and columns front to back");
    if (!unreadable.empty())
        diagnostics.warn(where + ": left out " + plural(unreadable.size(), "file") +
                         " that GDCM cannot read (damaged, or not DICOM): " + shortName(unreadable.front(), folder) +
                         (unreadable.size() > 1 ? " and " + std::to_string(unreadable.size() - 1) + " more" : ""));
    const SliceGeometry geometry = withPosition == slices.size()
                                       ? geometryFromPositions(slices, where, unreadable, folder, diagnostics)
                                       : geometryFromInstanceNumbers(slices, where, diagnostics);

    DicomVolume out;
    out.grid.dims = glm::ivec3(static_cast<int>(slices.front().columns), static_cast<int>(slices.front().rows),
                               static_cast<int>(slices.size()));
    const std::uint64_t count = checkedVoxelCount(out.grid.dims, limits, where);
    out.grid.voxelToWorld = lpsToRas(geometry.voxelToLps);
    out.values.resize(static_cast<std::size_t>(count));
    readPixels(slices, out);
    return out;
}

} // namespace ves::detail
