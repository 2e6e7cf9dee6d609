// Where the front ends find vesalius-probe: beside themselves (the build tree) or in
// ../libexec/vesalius/ (the installed layout), and nothing when neither holds a runnable one.
#include <filesystem>

#include "TestUtil.hpp"
#include "core/io/DatasetProbe.hpp"

using namespace ves;
using namespace ves::test;
namespace fs = std::filesystem;

namespace {

// Writes an empty file at `path` (creating its folders), executable or not.
void makeFile(const fs::path& path, bool executable)
{
    fs::create_directories(path.parent_path());
    writeText(path, "");
    fs::permissions(path, executable ? fs::perms::owner_all : (fs::perms::owner_read | fs::perms::owner_write));
}

} // namespace

TEST(DatasetProbe, FindsTheProbeBesideTheExecutable)
{
    TempDir dir;
    makeFile(dir / "bin/vesalius-probe", true);
    makeFile(dir / "libexec/vesalius/vesalius-probe", true);
    EXPECT_EQ(findProbe(dir / "bin"), dir / "bin/vesalius-probe"); // the build tree wins
}

TEST(DatasetProbe, FindsTheProbeInTheInstalledLayout)
{
    TempDir dir;
    makeFile(dir / "bin/vesalius", true);
    makeFile(dir / "libexec/vesalius/vesalius-probe", true);
    EXPECT_EQ(findProbe(dir / "bin"), dir / "libexec/vesalius/vesalius-probe");
}

TEST(DatasetProbe, SkipsFilesThatAreNotRunnable)
{
    TempDir dir;
    makeFile(dir / "bin/vesalius-probe", false);
    fs::create_directories(dir / "libexec/vesalius/vesalius-probe"); // a folder, not a program
    EXPECT_TRUE(findProbe(dir / "bin").empty());
    makeFile(dir / "libexec/vesalius/other", true);
    EXPECT_TRUE(findProbe(dir / "bin").empty());
}

TEST(DatasetProbe, NoProbeAnywhereGivesAnEmptyPath)
{
    TempDir dir;
    fs::create_directories(dir / "bin");
    EXPECT_TRUE(findProbe(dir / "bin").empty());
    EXPECT_TRUE(findProbe(dir / "no-such-folder").empty());
}
