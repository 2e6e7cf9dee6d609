#pragma once
// nibabel's NIfTI and Analyze test files as a corpus: where they are, what each must do (from
// tests/corpus/nibabel-nifti.tsv, the one table the core, CLI and window tests share), and how a
// case is laid out alone in a folder. The including target defines VES_TEST_SOURCE_DIR (tests/)
// and VES_NIBABEL_TEST_FILES (where python3-nibabel installs them; the environment variable of
// that name overrides it).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ves::test {

inline std::filesystem::path nibabelCorpusDir()
{
    if (const char* env = std::getenv("VES_NIBABEL_TEST_FILES"); env && *env)
        return env;
    return VES_NIBABEL_TEST_FILES;
}

inline std::string nibabelCorpusMissing()
{
    return "nibabel's test files are not at " + nibabelCorpusDir().string() +
           " (scripts/install-deps.sh installs python3-nibabel; VES_NIBABEL_TEST_FILES overrides the path)";
}

struct NibabelCase {
    std::string name;
    std::string outcome; // open, warn, refused or pair
    std::string detail;  // COLUMNSxROWSxSLICES, or for refused a fragment of the message
    std::string warning; // warn: a fragment of the warning
    bool opens() const { return outcome != "refused"; }
};

// The table's rows in order. Throws std::runtime_error for a malformed table.
inline std::vector<NibabelCase> readNibabelCorpusTable()
{
    const std::filesystem::path path = std::filesystem::path(VES_TEST_SOURCE_DIR) / "corpus" / "nibabel-nifti.tsv";
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error(path.string() + ": cannot read the corpus table");
    std::vector<NibabelCase> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream fields(line);
        NibabelCase row;
        std::getline(fields, row.name, '\t');
        std::getline(fields, row.outcome, '\t');
        std::getline(fields, row.detail, '\t');
        std::getline(fields, row.warning, '\t');
        const bool known =
            row.outcome == "open" || row.outcome == "warn" || row.outcome == "refused" || row.outcome == "pair";
        if (!known || row.detail.empty() || (row.outcome == "warn") == row.warning.empty())
            throw std::runtime_error(path.string() + ": malformed line: " + line);
        rows.push_back(row);
    }
    return rows;
}

// Copies the case's file into `folder` (a pair also gets a .img of int16 zeros of the size the
// table gives, and 4 KiB more for a vox_offset) and returns the path to open.
inline std::filesystem::path layOutNibabelCase(const NibabelCase& row, const std::filesystem::path& folder)
{
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(nibabelCorpusDir() / row.name, folder / row.name);
    if (row.outcome == "pair") {
        int x = 0, y = 0, z = 0;
        if (std::sscanf(row.detail.c_str(), "%dx%dx%d", &x, &y, &z) != 3)
            throw std::runtime_error(row.name + ": the size '" + row.detail + "' is not COLUMNSxROWSxSLICES");
        std::ofstream(folder / (std::filesystem::path(row.name).stem().string() + ".img"), std::ios::binary)
            << std::string(static_cast<std::size_t>(x) * y * z * 2 + 4096, '\0');
    }
    return folder / row.name;
}

} // namespace ves::test
