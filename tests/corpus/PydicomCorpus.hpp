#pragma once
// pydicom's DICOM test files as a corpus: where they are and what each must do, from
// tests/corpus/pydicom-dicom.tsv (the one table the core, CLI and window tests share). The
// including target defines VES_TEST_SOURCE_DIR (tests/) and VES_PYDICOM_TEST_FILES (the folder
// python3-pydicom installs them in; the environment variable of that name overrides it).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ves::test {

struct CorpusExpectation {
    bool opens = false;
    std::string detail; // opens: "COLUMNSxROWSxSLICES"; refused: a fragment of the message
};

inline std::filesystem::path pydicomCorpusDir()
{
    if (const char* env = std::getenv("VES_PYDICOM_TEST_FILES"); env && *env)
        return env;
    return VES_PYDICOM_TEST_FILES;
}

inline std::string pydicomCorpusMissing()
{
    return "pydicom's test files are not at " + pydicomCorpusDir().string() +
           " (scripts/install-deps.sh installs python3-pydicom; VES_PYDICOM_TEST_FILES overrides the path)";
}

// File name -> expectation, from lines "NAME<TAB>open<TAB>WxHxD" or "NAME<TAB>refused<TAB>FRAGMENT"
// (a fourth column is a comment). Throws std::runtime_error for a malformed table.
inline std::map<std::string, CorpusExpectation> readPydicomCorpusTable()
{
    const std::filesystem::path path = std::filesystem::path(VES_TEST_SOURCE_DIR) / "corpus" / "pydicom-dicom.tsv";
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path.string() + ": cannot read the corpus table");
    std::map<std::string, CorpusExpectation> table;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream fields(line);
        std::string name, outcome, detail;
        std::getline(fields, name, '\t');
        std::getline(fields, outcome, '\t');
        std::getline(fields, detail, '\t');
        if ((outcome != "open" && outcome != "refused") || detail.empty())
            throw std::runtime_error(path.string() + ": malformed line: " + line);
        if (!table.emplace(name, CorpusExpectation{outcome == "open", detail}).second)
            throw std::runtime_error(path.string() + ": " + name + " listed twice");
    }
    return table;
}

} // namespace ves::test
