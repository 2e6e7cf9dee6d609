// The DICOM test files pydicom ships (Debian's python3-pydicom; scripts/install-deps.sh installs
// it), each alone in a folder, through the core loader as every front end calls it: none may
// abort the process (the test runs in it: GDCM keeps its assertions) or hang it (ctest's timeout);
// each greyscale image opens with the size the table says, every other file is refused with a
// message that says what it is. The table, tests/corpus/pydicom-dicom.tsv, is shared with the CLI
// check (tests/cli/dicom-corpus.sh). Skipped, with a message, when pydicom's files are absent.
#include <fstream>

#include "../../corpus/PydicomCorpus.hpp"
#include "TestUtil.hpp"
#include "core/io/VolumeIO.hpp"

using namespace ves;
using namespace ves::test;
namespace fs = std::filesystem;

namespace {

std::string dimsText(const Volume& v)
{
    return std::to_string(v.grid.dims.x) + "x" + std::to_string(v.grid.dims.y) + "x" + std::to_string(v.grid.dims.z);
}

// Loads `file` alone in a fresh folder as the CT of a data set, as the window and the CLI do.
// Returns the error message ("" when it loaded); `volume` gets the CT when it loaded.
std::string loadAlone(const fs::path& file, const TempDir& dir, Volume& volume)
{
    const fs::path folder = dir / file.stem().string();
    fs::create_directories(folder);
    fs::copy_file(file, folder / file.filename());
    DatasetSpec spec;
    spec.ct = folder;
    Diagnostics diagnostics;
    try {
        Dataset data = loadDataset(spec, diagnostics);
        volume = std::move(data.ct);
    } catch (const LoadError& e) {
        return e.what();
    }
    return "";
}

#define SKIP_WITHOUT_CORPUS()                                                                                          \
    if (!fs::is_directory(pydicomCorpusDir()))                                                                         \
    GTEST_SKIP() << pydicomCorpusMissing()

} // namespace

TEST(DicomCorpus, EveryPydicomFileAloneOpensOrIsRefusedWithWhatItIs)
{
    SKIP_WITHOUT_CORPUS();
    const std::map<std::string, CorpusExpectation> table = readPydicomCorpusTable();
    ASSERT_GE(table.size(), 60u) << "the table lost its entries";
    std::map<std::string, bool> seen;
    for (const auto& [name, expectation] : table)
        seen[name] = false;
    TempDir dir;
    std::size_t opened = 0, refused = 0;
    for (const auto& entry : fs::directory_iterator(pydicomCorpusDir())) {
        if (!entry.is_regular_file() || entry.path().extension() != ".dcm")
            continue;
        const std::string name = entry.path().filename().string();
        SCOPED_TRACE(name);
        const auto it = table.find(name);
        if (it == table.end()) {
            ADD_FAILURE() << "pydicom ships " << name << ", which tests/corpus/pydicom-dicom.tsv does not list";
            continue;
        }
        seen[name] = true;
        Volume volume;
        const std::string error = loadAlone(entry.path(), dir, volume);
        if (it->second.opens) {
            EXPECT_EQ(error, "") << "a greyscale image was refused";
            if (error.empty()) {
                EXPECT_EQ(dimsText(volume), it->second.detail);
                ++opened;
            }
        } else {
            EXPECT_NE(error.find(it->second.detail), std::string::npos)
                << "the message lacks \"" << it->second.detail << "\": " << (error.empty() ? "(it loaded)" : error);
            EXPECT_NE(error.find(name), std::string::npos) << "the message does not name the file: " << error;
            EXPECT_LE(error.size(), 600u) << error;
            ++refused;
        }
    }
    for (const auto& [name, found] : seen)
        EXPECT_TRUE(found) << "the table lists " << name << ", which is not in " << pydicomCorpusDir();
    std::cout << opened << " opened, " << refused << " refused with their kind named\n";
}

// MR_small re-encoded seven ways (big endian twice, implicit VR, RLE, JPEG-LS, JPEG 2000 lossless,
// padded) decodes to the very voxels of MR_small, so that "opens" means "reads the right numbers".
TEST(DicomCorpus, MrSmallReencodingsDecodeToTheSameVoxels)
{
    SKIP_WITHOUT_CORPUS();
    TempDir dir;
    Volume reference;
    ASSERT_EQ(loadAlone(pydicomCorpusDir() / "MR_small.dcm", dir, reference), "");
    for (const char* name : {"MR_small_bigendian.dcm", "MR_small_expb.dcm", "MR_small_implicit.dcm", "MR_small_RLE.dcm",
                             "MR_small_jpeg_ls_lossless.dcm", "MR_small_jp2klossless.dcm", "MR_small_padded.dcm"}) {
        SCOPED_TRACE(name);
        Volume v;
        ASSERT_EQ(loadAlone(pydicomCorpusDir() / name, dir, v), "");
        ASSERT_EQ(v.grid.dims, reference.grid.dims);
        EXPECT_EQ(v.values, reference.values);
        EXPECT_EQ(v.grid.voxelToWorld, reference.grid.voxelToWorld);
    }
}

// pydicom's no_meta.dcm is CT_small without preamble and File Meta Information, but as shipped it
// starts with one stray byte (0x20) before the first element, so no reader parses it (pydicom
// itself reads one unknown element); the table expects it refused as not readable. Without that
// byte it is a well-formed data set without a meta header, and opens with CT_small's voxels.
TEST(DicomCorpus, DataSetWithoutMetaHeaderOpens)
{
    SKIP_WITHOUT_CORPUS();
    TempDir dir;
    std::ifstream in(pydicomCorpusDir() / "no_meta.dcm", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    ASSERT_EQ(bytes[0], ' ') << "pydicom's no_meta.dcm changed; revisit this test";
    writeText(dir / "no_meta_repaired.dcm", bytes.substr(1));
    Volume repaired, reference;
    ASSERT_EQ(loadAlone(dir / "no_meta_repaired.dcm", dir, repaired), "");
    ASSERT_EQ(loadAlone(pydicomCorpusDir() / "CT_small.dcm", dir, reference), "");
    ASSERT_EQ(repaired.grid.dims, reference.grid.dims);
    EXPECT_EQ(repaired.values, reference.values);
}

// GDCM prints notices through gdcm::Trace for some files it decodes anyway (693_J2KI.dcm: "Encapsulated
// stream has more bits actually stored on disk", MR_truncated.dcm: "Incomplete Pixel Data found",
// JPEG2000.dcm: spacing it does not handle); the reader turns those traces off, so the user sees our
// messages only. The 12-bit JPEG files (JPEG-lossy.dcm) also print libjpeg's own messages, which
// bypass gdcm::Trace and are not covered here.
TEST(DicomCorpus, GdcmNoticesDoNotReachStderr)
{
    SKIP_WITHOUT_CORPUS();
    TempDir dir;
    for (const char* name : {"693_J2KI.dcm", "MR_truncated.dcm", "JPEG2000.dcm"}) {
        SCOPED_TRACE(name);
        Volume v;
        testing::internal::CaptureStderr();
        const std::string error = loadAlone(pydicomCorpusDir() / name, dir, v);
        const std::string printed = testing::internal::GetCapturedStderr();
        EXPECT_EQ(error, "");
        EXPECT_EQ(printed, "");
    }
}
