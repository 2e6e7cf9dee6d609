// The sample data sets (core/io/Samples.hpp): where they are looked for, what a missing one says,
// and the attribution shipped with them. The real sample is loaded when the build tree has it.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "TestUtil.hpp"
#include "core/io/Samples.hpp"

using namespace ves;
using namespace ves::test;
namespace fs = std::filesystem;

namespace {

// Sets or unsets VES_SAMPLES_DIR for one test and puts the value of before back.
class SamplesDirVariable {
public:
    explicit SamplesDirVariable(const char* value)
    {
        if (const char* before = std::getenv(kSamplesDirVariable))
            m_before = before;
        if (value != nullptr)
            ::setenv(kSamplesDirVariable, value, 1);
        else
            ::unsetenv(kSamplesDirVariable);
    }
    ~SamplesDirVariable()
    {
        if (m_before)
            ::setenv(kSamplesDirVariable, m_before->c_str(), 1);
        else
            ::unsetenv(kSamplesDirVariable);
    }

private:
    std::optional<std::string> m_before;
};

// A samples root holding abdomen-ct/ with the given files (empty: only their presence counts).
void makeSampleFolder(const fs::path& root, std::initializer_list<const char*> files)
{
    fs::create_directories(root / "abdomen-ct");
    for (const char* file : files)
        writeText(root / "abdomen-ct" / file, "");
}

} // namespace

TEST(Samples, TheCatalogueHoldsTheAbdominalCtAndThePhantom)
{
    ASSERT_EQ(sampleCatalogue().size(), 2u);
    EXPECT_EQ(sampleCatalogue()[0].name, "abdomen-ct");
    EXPECT_EQ(sampleCatalogue()[0].title, "Abdominal CT (TotalSegmentator)");
    EXPECT_EQ(sampleCatalogue()[1].name, "phantom");
    EXPECT_TRUE(sampleCatalogue()[1].folder.empty());
    EXPECT_EQ(sampleNames(), "abdomen-ct, phantom");
    EXPECT_EQ(findSampleInfo("knee"), nullptr);
}

TEST(Samples, ThePhantomIsFoundWithoutAnyFolder)
{
    const SampleLookup lookup = locateSample("phantom", {});
    ASSERT_TRUE(lookup.spec) << lookup.error;
    EXPECT_TRUE(lookup.spec->phantom);
    EXPECT_TRUE(lookup.spec->ct.empty());
}

TEST(Samples, AnUnknownNameListsTheSamples)
{
    const SampleLookup lookup = locateSample("knee-mri", {"/nonexistent"});
    EXPECT_FALSE(lookup.spec);
    EXPECT_EQ(lookup.error, "unknown sample 'knee-mri': the samples are abdomen-ct, phantom");
}

TEST(Samples, TheAbdominalCtIsTheCtWithItsLabelsAndClasses)
{
    TempDir first, second;
    makeSampleFolder(first.path(), {"ct.nii.gz", "labels.nii.gz"}); // incomplete: skipped
    makeSampleFolder(second.path(), {"ct.nii.gz", "labels.nii.gz", "classes.tsv"});
    const SampleLookup lookup = locateSample("abdomen-ct", {first.path(), second.path()});
    ASSERT_TRUE(lookup.spec) << lookup.error;
    EXPECT_FALSE(lookup.spec->phantom);
    EXPECT_EQ(lookup.spec->ct, second / "abdomen-ct/ct.nii.gz");
    EXPECT_EQ(lookup.spec->labels, second / "abdomen-ct/labels.nii.gz");
    EXPECT_EQ(lookup.spec->classes, second / "abdomen-ct/classes.tsv");
    EXPECT_TRUE(lookup.spec->anatomy.empty());
}

TEST(Samples, AMissingSampleSaysWhatWhereAndWhatToDo)
{
    TempDir root;
    makeSampleFolder(root.path(), {"ct.nii.gz"});
    const SampleLookup lookup = locateSample("abdomen-ct", {root.path(), "/nonexistent/samples"});
    EXPECT_FALSE(lookup.spec);
    const std::string& e = lookup.error;
    EXPECT_NE(e.find("the sample 'abdomen-ct', Abdominal CT (TotalSegmentator), is not installed"), std::string::npos)
        << e;
    EXPECT_NE(e.find((root / "abdomen-ct").string() + " (no labels.nii.gz, classes.tsv)"), std::string::npos) << e;
    EXPECT_NE(e.find("/nonexistent/samples/abdomen-ct (no ct.nii.gz, labels.nii.gz, classes.tsv)"), std::string::npos)
        << e;
    EXPECT_NE(e.find("Install the vesalius package"), std::string::npos) << e;
    EXPECT_NE(e.find("-DVES_SAMPLE_DATA_DIR="), std::string::npos) << e;
    EXPECT_NE(e.find("--sample phantom"), std::string::npos) << e;
}

TEST(Samples, TheRootIsBesideTheProgramsFolderUnlessTheVariableNamesOne)
{
    {
        const SamplesDirVariable unset(nullptr);
        const std::vector<fs::path> roots = sampleRoots("/opt/vesalius/bin");
        ASSERT_EQ(roots.size(), 1u);
        EXPECT_EQ(roots[0], fs::path("/opt/vesalius/share/vesalius/samples"));
    }
    {
        const SamplesDirVariable empty("");
        EXPECT_EQ(sampleRoots("/usr/bin").at(0), fs::path("/usr/share/vesalius/samples"));
    }
    {
        const SamplesDirVariable set("/data/my-samples");
        const std::vector<fs::path> roots = sampleRoots("/usr/bin");
        ASSERT_EQ(roots.size(), 1u);
        EXPECT_EQ(roots[0], fs::path("/data/my-samples"));
    }
}

TEST(Samples, TheAttributionNamesTheLicences)
{
    const std::string_view ct = sampleAttribution("abdomen-ct");
    EXPECT_NE(ct.find("Creative Commons Attribution 4.0 International licence\n  (CC BY 4.0)"), std::string_view::npos);
    EXPECT_NE(ct.find("Wasserthal J. et al."), std::string_view::npos);
    EXPECT_NE(ct.find("the Apache License 2.0"), std::string_view::npos);
    EXPECT_NE(sampleAttribution("phantom").find("no patient data"), std::string_view::npos);
    EXPECT_TRUE(sampleAttribution("knee").empty());
}

// The build tree mirrors the installed layout (build/bin beside build/share/vesalius/samples), so
// this test program, in build/bin, finds the sample the build copied, and it loads.
TEST(Samples, TheBuildTreeHoldsTheSampleBesideThePrograms)
{
    if (!VES_BUILD_HAS_SAMPLE)
        GTEST_SKIP() << "this build has no abdominal CT sample (VES_SAMPLE_DATA_DIR lacked it at configure time)";
    const SamplesDirVariable unset(nullptr);
    const SampleLookup lookup = locateSample("abdomen-ct", sampleRootsBesideExecutable());
    ASSERT_TRUE(lookup.spec) << lookup.error;
    EXPECT_TRUE(fs::is_regular_file(lookup.spec->ct.parent_path() / kSampleAttributionFile));
    Diagnostics diagnostics;
    const Dataset data = loadDataset(*lookup.spec, diagnostics);
    ASSERT_TRUE(data.labels);
    EXPECT_EQ(data.ct.grid.dims, glm::ivec3(122, 101, 112)); // the grid the data folder's README states
    const AnatomyLabel* liver = data.anatomy.findLabel(5);   // classes.tsv: 5 liver
    ASSERT_NE(liver, nullptr);
    EXPECT_EQ(liver->defaultCaption(), "Liver");
    EXPECT_FALSE(liver->empty);
}
