#pragma once
// What a DICOM file is, and whether it is a greyscale slice we read, decided from its header
// before GDCM's image reader sees it (docs/RELIABILITY.md, "DICOM"). GDCM as Debian builds it keeps
// its assertions: a header field outside what it expects (Bits Allocated of 1, a dose grid
// without Number of Frames, ...) aborts the whole process. Every field it asserts on while
// decoding a greyscale slice is checked here first, so that such a file gets a message instead.
#include <optional>
#include <string>

namespace gdcm {
class File;
}

namespace ves::detail {

struct DicomFileVerdict {
    // What the file is, in words, for messages: "an RT plan (RT Plan Storage)".
    std::string kind;
    // The file holds Pixel Data: it is an image of some kind (a colour photo, a dose grid, a
    // slice), as opposed to a plan, a report or a directory.
    bool hasPixels = false;
    // Why we do not read it, starting with `kind`; empty for a greyscale slice we read.
    std::optional<std::string> refusal;
};

// `file` as gdcm::Reader::ReadUpToTag read it up to Pixel Data (that element included, when present).
DicomFileVerdict checkDicomFile(const gdcm::File& file);

} // namespace ves::detail
