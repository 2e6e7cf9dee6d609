#pragma once
// The catalogue of hostile inputs: every broken, hostile or absurd file the readers must
// answer with a clear message instead of a crash, a hang or a half-loaded scene. One list, used
// three ways: the unit test loads each case through the core, the CLI test runs vesalius-render on
// it (non-zero exit and the message), the GUI test opens it in the window (the message shown, the
// scene kept). docs/RELIABILITY.md quotes the count.
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/Dataset.hpp"

namespace ves::hostile {

enum class Outcome {
    Rejected, // loading fails with a LoadError holding every fragment; nothing changes
    Warned    // loading succeeds with a warning holding every fragment
};

struct HostileCase {
    std::string name;  // unique; also the case's folder name
    std::string input; // what is wrong with it, in words
    Outcome outcome = Outcome::Rejected;
    std::vector<std::string> fragments; // all appear in the message (error or warnings)
    DatasetSpec spec;                   // the data set to open (the good small one for session cases)
    std::filesystem::path session;      // a session to apply after opening spec; empty for none
};

// Writes every case's files under `dir` (one folder per case, plus `base/` with a good small
// CT, label map and description) and returns the cases. Throws std::runtime_error when a file
// cannot be written. Writes about 60 MB (10^6 labels); files over the size limits are sparse.
std::vector<HostileCase> writeCatalogue(const std::filesystem::path& dir);

// The good data set every case derives from: 8 x 6 x 4 CT, labels 1 and 2, both described.
DatasetSpec baseSpec(const std::filesystem::path& dir);

const char* toString(Outcome outcome);

} // namespace ves::hostile
