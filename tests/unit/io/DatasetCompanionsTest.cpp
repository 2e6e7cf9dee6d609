// The companions of a CT (File > Open, drag and drop) and the recent-files form of a data set.
#include <gtest/gtest.h>

#include "TestUtil.hpp"
#include "core/io/DatasetCompanions.hpp"

using namespace ves;
using ves::test::TempDir;
using ves::test::writeText;

TEST(DatasetCompanions, ATotalSegmentatorFolderGetsItsCtLabelsAndClasses)
{
    TempDir dir;
    for (const char* name : {"ct.nii.gz", "labels.nii.gz", "classes.tsv"})
        writeText(dir / name, "x");
    const DatasetSpec spec = specWithCompanions(dir.path());
    EXPECT_EQ(spec.ct, dir / "ct.nii.gz");
    EXPECT_EQ(spec.labels, dir / "labels.nii.gz");
    EXPECT_EQ(spec.classes, dir / "classes.tsv");
    EXPECT_TRUE(spec.anatomy.empty());
    // The CT file itself gets the same companions.
    const DatasetSpec fromFile = specWithCompanions(dir / "ct.nii.gz");
    EXPECT_EQ(fromFile.ct, dir / "ct.nii.gz");
    EXPECT_EQ(fromFile.labels, dir / "labels.nii.gz");
}

TEST(DatasetCompanions, AnatomyXmlWinsOverClassesAndAMaskFolderIsALabelMap)
{
    TempDir dir;
    writeText(dir / "ct.nrrd", "x");
    writeText(dir / "anatomy.xml", "x");
    writeText(dir / "classes.tsv", "x");
    std::filesystem::create_directories(dir / "segmentations");
    const DatasetSpec spec = specWithCompanions(dir.path());
    EXPECT_EQ(spec.ct, dir / "ct.nrrd");
    EXPECT_EQ(spec.labels, dir / "segmentations");
    EXPECT_EQ(spec.anatomy, dir / "anatomy.xml");
    EXPECT_TRUE(spec.classes.empty());
}

TEST(DatasetCompanions, ALabelMapIsNeverItsOwnCtAndMissingPathsAreKept)
{
    TempDir dir;
    writeText(dir / "labels.nii.gz", "x");
    const DatasetSpec spec = specWithCompanions(dir / "labels.nii.gz");
    EXPECT_EQ(spec.ct, dir / "labels.nii.gz");
    EXPECT_TRUE(spec.labels.empty());
    // A DICOM folder without companions stays the CT.
    std::filesystem::create_directories(dir / "dicom");
    EXPECT_EQ(specWithCompanions(dir / "dicom").ct, dir / "dicom");
    // A path that does not exist is kept, so that loading names it in its error.
    const DatasetSpec missing = specWithCompanions(dir / "nowhere" / "ct.nii");
    EXPECT_EQ(missing.ct, dir / "nowhere" / "ct.nii");
    EXPECT_TRUE(missing.labels.empty() && missing.anatomy.empty() && missing.classes.empty());
}

TEST(DatasetCompanions, RecentEntriesRoundTrip)
{
    DatasetSpec spec;
    spec.ct = "/data/case 1/ct.nii.gz";
    spec.labels = "/data/case 1/labels.nii.gz";
    spec.classes = "/data/case 1/classes.tsv";
    const DatasetSpec back = decodeDatasetSpec(encodeDatasetSpec(spec));
    EXPECT_EQ(back.ct, spec.ct);
    EXPECT_EQ(back.labels, spec.labels);
    EXPECT_TRUE(back.anatomy.empty());
    EXPECT_EQ(back.classes, spec.classes);
    EXPECT_FALSE(back.phantom);
    DatasetSpec phantom;
    phantom.phantom = true;
    EXPECT_EQ(encodeDatasetSpec(phantom), "phantom");
    EXPECT_TRUE(decodeDatasetSpec("phantom").phantom);
    EXPECT_EQ(decodeDatasetSpec("/only/ct.nii").ct, "/only/ct.nii"); // older entries with fewer fields
}
