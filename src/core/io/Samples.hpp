#pragma once
// The sample data sets that come with Vesalius: File > Open sample in the window, --sample NAME
// on the command line. The torso phantom is compiled into the programs; the abdominal CT
// (TotalSegmentator's example CT with its labels and class list) is a folder of files installed
// beside the programs, in <prefix>/share/vesalius/samples/abdomen-ct/ (bin/ and share/ under one
// prefix). The build tree has the same layout (build/bin, build/share/vesalius/samples: the build
// copies the sample there, cmake/Samples.cmake), so the same lookup works during development.
// No Qt, no GL.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/Dataset.hpp"

namespace ves {

struct SampleInfo {
    std::string_view name;   // what --sample takes: "abdomen-ct", "phantom"
    std::string_view title;  // what the menu shows: "Abdominal CT (TotalSegmentator)"
    std::string_view folder; // the folder under the samples root; empty for the embedded phantom
};

// Every sample, in menu order: the abdominal CT, then the torso phantom.
const std::vector<SampleInfo>& sampleCatalogue();
// The sample called `name`, or nullptr.
const SampleInfo* findSampleInfo(std::string_view name);
// "abdomen-ct, phantom": the names --sample takes, for messages.
std::string sampleNames();

// The environment variable that, when set, names the only samples root searched (tests, or a
// sample folder kept elsewhere).
inline constexpr const char* kSamplesDirVariable = "VES_SAMPLES_DIR";

// The samples roots searched, in order: $VES_SAMPLES_DIR alone when it is set and not empty; else
// <executableDir>/../share/vesalius/samples (the installed layout, and the build tree's).
std::vector<std::filesystem::path> sampleRoots(const std::filesystem::path& executableDir);
// sampleRoots for the folder of the running executable (/proc/self/exe).
std::vector<std::filesystem::path> sampleRootsBesideExecutable();

// The files of the abdominal CT's folder; all must be there for the sample to count as installed.
inline constexpr std::string_view kSampleCtFile = "ct.nii.gz";
inline constexpr std::string_view kSampleLabelsFile = "labels.nii.gz";
inline constexpr std::string_view kSampleClassesFile = "classes.tsv";
// The attribution of the data, installed beside them (its text is sampleAttribution()).
inline constexpr std::string_view kSampleAttributionFile = "ATTRIBUTION";

// Where a sample was found, or why not.
struct SampleLookup {
    std::optional<DatasetSpec> spec; // set when found: the data set to load
    std::string error;               // when not: what is missing, where it was looked for, and what to do
};

// Finds the sample `name` under `roots` (the phantom needs none). An unknown name, or a sample
// folder lacking one of its files under every root, gives the error and no spec.
SampleLookup locateSample(std::string_view name, const std::vector<std::filesystem::path>& roots);

// The attribution and licence text of the sample `name` as shipped beside it (the phantom's says
// it is ours); empty for an unknown name. Compiled in, so the About box shows it even when the
// sample is not installed.
std::string_view sampleAttribution(std::string_view name);

} // namespace ves
