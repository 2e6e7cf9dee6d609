// Fuzz target: the volume loading path (detectVolumeFormat, our header validation, the VTK readers
// and the checks of their output) through the real loadVolume / loadLabelMap on temporary files.
// The first byte (low 3 bits) picks the extension (.nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, .vti), CT or label
// map, whether the file is gzip-compressed as written, and whether the rest is split at kSeparator
// into the file and a detached data file "data.raw" next to it (for .mhd / .nhdr headers).
// Limits are small (kMaxVoxels), so a result must be within them, and the test runs with a low
// -malloc_limit_mb: a hostile header must not make the loaders allocate beyond them.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include <vtkOutputWindow.h>
#include <zlib.h>

#include "FuzzCheck.hpp"
#include "core/Error.hpp"
#include "core/io/VolumeIO.hpp"

namespace {

namespace fs = std::filesystem;
using ves::fuzz::require;

constexpr std::uint64_t kMaxVoxels = std::uint64_t(1) << 16;
constexpr std::string_view kSeparator = "\n@DATA@\n";
constexpr const char* kExtensions[] = {".nii", ".nii.gz", ".mha", ".mhd", ".nrrd", ".nhdr", ".vti"};

// A private folder for this process's temporary files, removed at exit.
const fs::path& workDir()
{
    static const fs::path dir = [] {
        std::string pattern = (fs::temp_directory_path() / "ves-fuzz-volume-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            ves::fuzz::invariantBroken("cannot create a temporary folder");
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(workDir(), ec);
        });
        return fs::path(pattern);
    }();
    return dir;
}

void writeFile(const fs::path& path, std::string_view bytes, bool gzip)
{
    if (gzip) {
        gzFile f = gzopen(path.string().c_str(), "wb1");
        require(f != nullptr, "cannot open " + path.string());
        if (!bytes.empty())
            require(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) == static_cast<int>(bytes.size()),
                    "cannot write " + path.string());
        gzclose(f);
        return;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    require(static_cast<bool>(out), "cannot write " + path.string());
}

bool finiteMatrix(const glm::dmat4& m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                return false;
    return true;
}

std::uint64_t checkedGrid(const ves::VolumeGrid& grid)
{
    require(grid.dims.x > 0 && grid.dims.y > 0 && grid.dims.z > 0, "a loaded grid has non-positive dims");
    const std::uint64_t count = std::uint64_t(grid.dims.x) * std::uint64_t(grid.dims.y) * std::uint64_t(grid.dims.z);
    require(count <= kMaxVoxels, "a loaded grid exceeds the voxel limit");
    require(finiteMatrix(grid.voxelToWorld), "a loaded grid has a non-finite matrix");
    return count;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // VTK's readers report through events the loaders observe; their nested helpers would also
    // print every complaint to stderr, which only slows the fuzzer down.
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    workDir();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0)
        return 0;
    const unsigned mode = data[0];
    const char* extension = kExtensions[(mode & 0x07) % 7]; // low 3 bits; 7 is .nii again
    const bool labelMap = (mode & 0x08) != 0;
    const bool gzip = (mode & 0x10) != 0;
    const bool split = (mode & 0x20) != 0;
    std::string_view content(reinterpret_cast<const char*>(data) + 1, size - 1);
    std::string_view detached;
    const fs::path dataFile = workDir() / "data.raw";
    std::error_code ec;
    fs::remove(dataFile, ec);
    if (split) {
        if (const auto at = content.find(kSeparator); at != std::string_view::npos) {
            detached = content.substr(at + kSeparator.size());
            content = content.substr(0, at);
            writeFile(dataFile, detached, false);
        }
    }
    const fs::path path = workDir() / (std::string("input") + extension);
    writeFile(path, content, gzip);

    const ves::LoadLimits limits{kMaxVoxels};
    ves::Diagnostics diagnostics;
    try {
        if (labelMap) {
            const ves::LabelMap labels = ves::loadLabelMap(path, diagnostics, limits);
            const std::uint64_t count = checkedGrid(labels.grid);
            require(labels.segmentIndex.size() == count, "label map size differs from its grid");
            require(labels.labelValues.size() == labels.voxelCounts.size() && !labels.labelValues.empty() &&
                        labels.labelValues[0] == 0,
                    "label values and counts disagree");
            for (std::size_t i = 2; i < labels.labelValues.size(); ++i)
                require(labels.labelValues[i - 1] < labels.labelValues[i], "label values 1..n not increasing");
            for (const std::uint16_t s : labels.segmentIndex)
                require(s < labels.segmentCount(), "a voxel has a segment index beyond the label values");
        } else {
            const ves::Volume volume = ves::loadVolume(path, diagnostics, limits);
            const std::uint64_t count = checkedGrid(volume.grid);
            require(volume.values.size() == count, "volume size differs from its grid");
            for (const float v : volume.values)
                require(std::isfinite(v), "a loaded volume holds a non-finite value");
        }
    } catch (const std::exception& e) {
        if (!dynamic_cast<const ves::LoadError*>(&e))
            ves::fuzz::rejectedWithoutLoadError(e);
        // The documented error path: LoadError for unusable files.
        static const bool verbose = std::getenv("VES_FUZZ_VERBOSE") != nullptr; // to check seeds by hand
        if (verbose)
            std::fprintf(stderr, "rejected: %s\n", e.what());
    }
    fs::remove(path, ec);
    return 0;
}
