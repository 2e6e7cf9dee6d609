#pragma once
// Helpers shared by the unit tests: temporary folders, small synthetic volumes.
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "core/io/Dataset.hpp"
#include "core/model/Volume.hpp"

namespace ves::test {

// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
public:
    TempDir()
    {
        std::random_device rd;
        m_path =
            std::filesystem::temp_directory_path() / ("vesalius-test-" + std::to_string(rd()) + std::to_string(rd()));
        std::filesystem::create_directories(m_path);
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

private:
    std::filesystem::path m_path;
};

inline void writeText(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

inline std::filesystem::path realDataDir()
{
    return std::filesystem::path(VES_TEST_DATA_DIR) / "totalseg-abdomen";
}

// The real abdominal CT as TotalSegmentator writes it: CT, label map and class list.
inline DatasetSpec realCtSpec()
{
    DatasetSpec spec;
    spec.ct = realDataDir() / "ct.nii.gz";
    spec.labels = realDataDir() / "labels.nii.gz";
    spec.classes = realDataDir() / "classes.tsv";
    return spec;
}

// A volume whose value encodes its voxel position: v = i + 10 j + 100 k - 500.
inline Volume rampVolume(glm::ivec3 dims, const glm::dmat4& voxelToWorld)
{
    Volume v;
    v.grid.dims = dims;
    v.grid.voxelToWorld = voxelToWorld;
    v.values.resize(v.grid.voxelCount());
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i)
                v.values[v.index(i, j, k)] = static_cast<float>(i + 10 * j + 100 * k - 500);
    return v;
}

// `f` must throw a LoadError (the type every front end reports to the user) whose message holds
// every fragment; any other exception is a failure too, with its message.
inline void expectThrowsWith(const std::function<void()>& f, const std::vector<std::string>& fragments)
{
    try {
        f();
        ADD_FAILURE() << "expected a LoadError";
    } catch (const LoadError& e) {
        const std::string message = e.what();
        for (const std::string& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos)
                << "message '" << message << "' lacks '" << fragment << "'";
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected a LoadError, got another exception: " << e.what();
    }
}

} // namespace ves::test
