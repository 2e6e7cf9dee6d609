#include "core/io/DicomFileCheck.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <vector>

#include <gdcmAttribute.h>
#include <gdcmDataSet.h>
#include <gdcmFile.h>
#include <gdcmMediaStorage.h>
#include <gdcmTag.h>
#include <gdcmUIDs.h>

namespace ves::detail {

namespace {

constexpr std::string_view kWhatWeOpen = "Vesalius opens greyscale image series such as CT and MR";

// SOP classes that are not images of anatomy, by UID (a class or a family of classes): the first
// entry whose UID is the file's, or a prefix of it followed by a dot, decides. `noun` empty: an
// image class that we read (listed so that its family's entry below does not catch it).
struct ClassEntry {
    std::string_view uid;
    std::string_view noun; // "an RT plan"
    std::string_view tail; // "not an image"
};
constexpr ClassEntry kClasses[] = {
    {"1.2.840.10008.1.3.10", "a DICOMDIR",
     "an index of the files on a disc, not an image; open the folder that "
     "holds the image files of one series"},
    {"1.2.840.10008.5.1.4.1.1.481.1", "", ""}, // RT Image: a greyscale projection image
    {"1.2.840.10008.5.1.4.1.1.481.2", "an RT dose grid", "radiation dose, not an image of anatomy"},
    {"1.2.840.10008.5.1.4.1.1.481.3", "an RT structure set", "radiotherapy contours, not an image"},
    {"1.2.840.10008.5.1.4.1.1.481.5", "an RT plan", "a radiotherapy treatment plan, not an image"},
    {"1.2.840.10008.5.1.4.1.1.481.8", "an RT plan", "a radiotherapy treatment plan, not an image"},
    {"1.2.840.10008.5.1.4.1.1.481", "a radiotherapy record", "not an image"},
    {"1.2.840.10008.5.1.4.1.1.88", "a structured report", "a document, not an image"},
    {"1.2.840.10008.5.1.4.1.1.9", "a waveform", "an ECG or other signal, not an image"},
    {"1.2.840.10008.5.1.4.1.1.66.4", "a DICOM SEG segmentation",
     "binary masks, not an image of anatomy; convert it to a NIfTI label map to use it as labels"},
    {"1.2.840.10008.5.1.4.1.1.66", "a registration, fiducials or raw-data object", "not an image"},
    {"1.2.840.10008.5.1.4.1.1.11", "a presentation state", "display settings for other images, not an image"},
    {"1.2.840.10008.5.1.4.1.1.104", "an encapsulated document", "a PDF or CDA file, not an image"},
};

// Enhanced and legacy-converted multi-frame classes: one file holds the whole series, each frame's
// position and orientation in the per-frame functional groups rather than in Image Position
// (Patient). Refused by name whatever their Number of Frames, so that none opens as a single slice.
struct EnhancedEntry {
    std::string_view uid;
    std::string_view modality; // "CT"
};
constexpr EnhancedEntry kEnhancedClasses[] = {
    {"1.2.840.10008.5.1.4.1.1.2.1", "CT"},  {"1.2.840.10008.5.1.4.1.1.2.2", "CT"},
    {"1.2.840.10008.5.1.4.1.1.4.1", "MR"},  {"1.2.840.10008.5.1.4.1.1.4.4", "MR"},
    {"1.2.840.10008.5.1.4.1.1.130", "PET"}, {"1.2.840.10008.5.1.4.1.1.128.1", "PET"},
};

const EnhancedEntry* enhancedEntry(std::string_view uid)
{
    for (const EnhancedEntry& e : kEnhancedClasses)
        if (uid == e.uid)
            return &e;
    return nullptr;
}

const ClassEntry* classEntry(std::string_view uid)
{
    for (const ClassEntry& e : kClasses)
        if (uid == e.uid ||
            (uid.size() > e.uid.size() && uid.substr(0, e.uid.size()) == e.uid && uid[e.uid.size()] == '.'))
            return &e;
    return nullptr;
}

// The element's bytes as text, trailing padding (space, NUL) removed; empty when absent.
std::string textOf(const gdcm::DataSet& ds, const gdcm::Tag& tag)
{
    if (!ds.FindDataElement(tag))
        return {};
    const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
    if (!bv || !bv->GetPointer())
        return {};
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0'))
        s.pop_back();
    while (!s.empty() && s.front() == ' ')
        s.erase(s.begin());
    return s;
}

// The SOP class the file states: the data set's SOP Class UID, else the file meta header's Media
// Storage SOP Class UID (GDCM's order); empty when it states none.
std::string sopClassUid(const gdcm::File& file)
{
    std::string uid = textOf(file.GetDataSet(), gdcm::Tag(0x0008, 0x0016));
    if (uid.empty())
        uid = textOf(file.GetHeader(), gdcm::Tag(0x0002, 0x0002));
    return uid;
}

std::string className(const std::string& uid)
{
    if (uid.empty())
        return "no SOP Class UID";
    gdcm::UIDs uids;
    if (uids.SetFromUID(uid.c_str()) && uids.GetName() && *uids.GetName())
        return uids.GetName();
    return "SOP Class " + uid;
}

// A US (unsigned short) field of one value, read the way GDCM's Attribute reads it, after checking
// what its assertions demand (VR US, or unknown in an implicit-VR file; two bytes). nullopt when
// absent or empty; `problem` set when present but malformed.
std::optional<unsigned> usField(const gdcm::DataSet& ds, const gdcm::Tag& tag, const char* name, std::string& problem)
{
    if (!ds.FindDataElement(tag))
        return std::nullopt;
    const gdcm::DataElement& de = ds.GetDataElement(tag);
    if (de.IsEmpty())
        return std::nullopt;
    const gdcm::VR vr = de.GetVR();
    const gdcm::ByteValue* bv = de.GetByteValue();
    char number[16];
    std::snprintf(number, sizeof number, " (%04X,%04X)", tag.GetGroup(), tag.GetElement());
    const std::string label = name + std::string(number);
    if (!gdcm::VR(gdcm::VR::US).Compatible(vr)) { // true for US, US_SS, UN and implicit (INVALID)
        problem = label + " is stored as " + gdcm::VR::GetVRString(vr) + " instead of US (a damaged header)";
        return std::nullopt;
    }
    if (!bv || bv->GetLength() != 2) {
        problem = label + " holds " + std::to_string(bv ? static_cast<std::uint32_t>(bv->GetLength()) : 0u) +
                  " bytes instead of one 2-byte number (a damaged header)";
        return std::nullopt;
    }
    gdcm::Attribute<0x0028, 0x0010> value; // any US VM1 attribute: only its tag differs
    gdcm::DataElement copy(de);
    copy.SetTag(value.GetTag());
    value.SetFromDataElement(copy);
    return value.GetValue();
}

// A decimal integer (IS); nullopt when the text is not one.
std::optional<long> integerOf(const std::string& text)
{
    long v = 0;
    const char* end = text.data() + text.size();
    const char* begin = text.data() + (!text.empty() && text.front() == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (text.empty() || ec != std::errc() || ptr != end)
        return std::nullopt;
    return v;
}

std::size_t valueCount(const std::string& multiValued)
{
    if (multiValued.empty())
        return 0;
    std::size_t n = 1;
    for (const char c : multiValued)
        n += c == '\\';
    return n;
}

// The fields GDCM's image reader asserts on (Debian keeps the assertions: a failed one aborts the
// process), for an image file, and the pixel-format fields we need sane besides; empty when all
// are in bounds. Mirrors gdcm::PixelFormat (Samples per Pixel 1, 3 or 4; Bits Allocated a multiple
// of 8: we take 8, 16 and 32, what the series reader converts), gdcm::Attribute (the VR of every
// US field it reads) and gdcm::ImageHelper's spacing of RT dose grids (Number of Frames and two or
// more Grid Frame Offset Vector values). A US field of other than 2 bytes, Pixel Representation
// above 1 and Number of Frames that is not a whole number GDCM would read somehow; we refuse them
// as the damaged headers they are.
std::string fieldProblem(const gdcm::DataSet& ds, const gdcm::MediaStorage& ms)
{
    std::string problem;
    struct UsField {
        gdcm::Tag tag;
        const char* name;
    };
    const UsField usFields[] = {{{0x0028, 0x0010}, "Rows"},
                                {{0x0028, 0x0011}, "Columns"},
                                {{0x0028, 0x0002}, "Samples per Pixel"},
                                {{0x0028, 0x0006}, "Planar Configuration"},
                                {{0x0028, 0x0100}, "Bits Allocated"},
                                {{0x0028, 0x0101}, "Bits Stored"},
                                {{0x0028, 0x0102}, "High Bit"},
                                {{0x0028, 0x0103}, "Pixel Representation"}};
    for (const UsField& f : usFields) {
        (void)usField(ds, f.tag, f.name, problem);
        if (!problem.empty())
            return problem;
    }
    const auto rows = usField(ds, gdcm::Tag(0x0028, 0x0010), "Rows", problem);
    const auto columns = usField(ds, gdcm::Tag(0x0028, 0x0011), "Columns", problem);
    if (!rows || !columns)
        return std::string(!rows && !columns ? "Rows (0028,0010) and Columns (0028,0011) are"
                           : !rows           ? "Rows (0028,0010) is"
                                             : "Columns (0028,0011) is") +
               " missing, so the size of the image is unknown";
    if (*rows == 0 || *columns == 0)
        return "the image is " + std::to_string(*columns) + " x " + std::to_string(*rows) +
               " pixels (Columns (0028,0011) x Rows (0028,0010)); both must be above 0";
    const auto samples = usField(ds, gdcm::Tag(0x0028, 0x0002), "Samples per Pixel", problem);
    if (samples && *samples != 1 && *samples != 3 && *samples != 4)
        return "Samples per Pixel (0028,0002) is " + std::to_string(*samples) + "; DICOM allows 1, 3 or 4";
    const auto bitsAllocated = usField(ds, gdcm::Tag(0x0028, 0x0100), "Bits Allocated", problem);
    if (!bitsAllocated)
        return "Bits Allocated (0028,0100) is missing, so the size of a pixel is unknown";
    if (*bitsAllocated != 8 && *bitsAllocated != 16 && *bitsAllocated != 32)
        return "Bits Allocated (0028,0100) is " + std::to_string(*bitsAllocated) +
               (*bitsAllocated == 1 ? " (a binary mask)" : "") + "; Vesalius reads 8-, 16- and 32-bit pixels";
    const auto representation = usField(ds, gdcm::Tag(0x0028, 0x0103), "Pixel Representation", problem);
    if (representation && *representation > 1)
        return "Pixel Representation (0028,0103) is " + std::to_string(*representation) +
               "; it must be 0 (unsigned) or 1 (signed)";
    const gdcm::Tag framesTag(0x0028, 0x0008);
    const std::string frames = textOf(ds, framesTag);
    if (!frames.empty() && !integerOf(frames))
        return "Number of Frames (0028,0008) is '" + frames + "', not a whole number";
    if (!frames.empty() && *integerOf(frames) < 1)
        return "Number of Frames (0028,0008) is " + frames + "; an image has at least one frame";
    const gdcm::Tag offsetsTag(0x3004, 0x000c);
    if (ms == gdcm::MediaStorage::RTDoseStorage && ds.FindDataElement(offsetsTag) &&
        !ds.GetDataElement(offsetsTag).IsEmpty()) {
        const gdcm::VR vr = ds.GetDataElement(offsetsTag).GetVR();
        if (!(vr == gdcm::VR::INVALID || vr == gdcm::VR::UN || vr == gdcm::VR::DS))
            return std::string("Grid Frame Offset Vector (3004,000C) is stored as ") + gdcm::VR::GetVRString(vr) +
                   " instead of DS (a damaged header)";
        if (frames.empty())
            return "Grid Frame Offset Vector (3004,000C) is present but Number of Frames (0028,0008) is missing "
                   "(an incomplete header)";
        if (valueCount(textOf(ds, offsetsTag)) < 2)
            return "Grid Frame Offset Vector (3004,000C) holds fewer than 2 offsets (an incomplete header)";
    }
    return {};
}

} // namespace

DicomFileVerdict checkDicomFile(const gdcm::File& file)
{
    const gdcm::DataSet& ds = file.GetDataSet();
    gdcm::MediaStorage ms;
    ms.SetFromFile(file);
    const std::string uid = sopClassUid(file);
    const std::string name = className(uid);
    const ClassEntry* entry = classEntry(uid);
    DicomFileVerdict verdict;
    verdict.hasPixels = ds.FindDataElement(gdcm::Tag(0x7fe0, 0x0010));
    const std::string noun = entry && !entry->noun.empty() ? std::string(entry->noun)
                             : verdict.hasPixels           ? std::string("an image")
                                                           : std::string("a DICOM object");
    verdict.kind = noun + " (" + name + ")";
    if (!verdict.hasPixels) {
        verdict.refusal = verdict.kind +
                          (entry && !entry->noun.empty() ? ", " + std::string(entry->tail)
                                                         : std::string(" without pixel data, not an image")) +
                          "; " + std::string(kWhatWeOpen);
        return verdict;
    }
    // Before anything else: whatever the file is, GDCM must not see a field it asserts on.
    if (const std::string problem = fieldProblem(ds, ms); !problem.empty()) {
        verdict.refusal = verdict.kind + " that Vesalius cannot read: " + problem;
        return verdict;
    }
    if (entry && !entry->noun.empty()) {
        verdict.refusal = verdict.kind + ", " + std::string(entry->tail) + "; " + std::string(kWhatWeOpen);
        return verdict;
    }
    if (const EnhancedEntry* enhanced = enhancedEntry(uid)) {
        const std::string frames = textOf(ds, gdcm::Tag(0x0028, 0x0008));
        verdict.kind = "an enhanced multi-frame " + std::string(enhanced->modality) + " image (" + name + ")";
        verdict.refusal = "an enhanced multi-frame " + std::string(enhanced->modality) + " image (" + name + ", " +
                          (frames.empty() ? std::string("no Number of Frames") : frames + " frames") +
                          " in one file) that Vesalius cannot read: it keeps each slice's position in per-frame "
                          "functional groups. Convert it to NIfTI with dcm2niix, or export the series from the "
                          "scanner or PACS as classic single-frame " +
                          std::string(enhanced->modality) + " slices";
        return verdict;
    }
    std::string unused;
    const auto samples = usField(ds, gdcm::Tag(0x0028, 0x0002), "Samples per Pixel", unused);
    const std::string photometric = textOf(ds, gdcm::Tag(0x0028, 0x0004));
    const bool colourPhotometric = !photometric.empty() && photometric != "MONOCHROME1" && photometric != "MONOCHROME2";
    if ((samples && *samples != 1) || colourPhotometric) {
        verdict.refusal = "a colour image (" + name + "; Photometric Interpretation " +
                          (photometric.empty() ? std::string("absent") : photometric) + ", " +
                          std::to_string(samples.value_or(1)) + " samples per pixel); " + std::string(kWhatWeOpen);
        return verdict;
    }
    const std::string frames = textOf(ds, gdcm::Tag(0x0028, 0x0008));
    if (!frames.empty() && *integerOf(frames) > 1) {
        verdict.refusal = "a multi-frame image (" + name + ", " + frames +
                          " frames in one file); Vesalius reads series of one slice per file: export the series as "
                          "single-frame DICOM or as NIfTI";
        return verdict;
    }
    return verdict;
}

} // namespace ves::detail
