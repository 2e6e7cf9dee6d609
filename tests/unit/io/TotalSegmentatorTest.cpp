// Tests of TotalSegmentator import (feature D2): the embedded class table, captions, class-list and
// NIfTI-extension parsing, and the grouped anatomy description.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "TotalSegmentatorClassNames.hpp"
#include "core/Error.hpp"
#include "core/io/TotalSegmentator.hpp"

namespace {

using ves::Anatomy;
using ves::AnatomyGroup;
using ves::AnatomyLabel;
using ves::LoadError;
using ves::SegmentClass;

const std::filesystem::path kRealClasses =
    std::filesystem::path(VES_TEST_DATA_DIR) / "totalseg-abdomen" / "classes.tsv";

using ves::test::kV1Classes;
using ves::test::kV2Classes;

std::vector<SegmentClass> numbered(const std::vector<std::string>& names)
{
    std::vector<SegmentClass> classes;
    for (std::size_t i = 0; i < names.size(); ++i)
        classes.push_back({static_cast<std::int64_t>(i + 1), names[i]});
    return classes;
}

// Group names from the root's child down to the group holding label `id`; empty when absent.
bool findPath(const AnatomyGroup& group, std::int64_t id, std::vector<std::string>& path)
{
    for (const AnatomyLabel& l : group.labels)
        if (l.id == id)
            return true;
    for (const AnatomyGroup& child : group.groups) {
        path.push_back(child.defaultName());
        if (findPath(child, id, path))
            return true;
        path.pop_back();
    }
    return false;
}

std::vector<std::string> pathOf(const Anatomy& anatomy, std::int64_t id)
{
    std::vector<std::string> path;
    if (!findPath(anatomy.root, id, path))
        path.clear();
    return path;
}

const AnatomyGroup* childNamed(const AnatomyGroup& group, const std::string& name)
{
    for (const AnatomyGroup& g : group.groups)
        if (g.defaultName() == name)
            return &g;
    return nullptr;
}

// Expects `f` to throw LoadError whose message contains every one of `parts`.
template <typename F> void expectLoadError(F&& f, const std::vector<std::string>& parts)
{
    try {
        f();
        ADD_FAILURE() << "expected a LoadError";
    } catch (const LoadError& e) {
        const std::string message = e.what();
        for (const std::string& part : parts)
            EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing from: " << message;
    }
}

const std::set<std::string> kSystems = {"Digestive system",   "Urinary system",     "Reproductive system",
                                        "Circulatory system", "Respiratory system", "Skeletal system",
                                        "Muscular system",    "Endocrine system",   "Nervous system"};

void expectAllInSystems(const std::vector<std::string>& names, std::size_t count)
{
    ASSERT_EQ(names.size(), count);
    ASSERT_EQ(std::set<std::string>(names.begin(), names.end()).size(), count) << "duplicate name in the list";
    const Anatomy anatomy = ves::buildTotalSegmentatorAnatomy(numbered(names));
    EXPECT_EQ(anatomy.labelCount(), count);
    for (std::size_t i = 0; i < names.size(); ++i) {
        SCOPED_TRACE(names[i]);
        EXPECT_TRUE(ves::isKnownTotalSegmentatorClass(names[i]));
        const std::vector<std::string> path = pathOf(anatomy, static_cast<std::int64_t>(i + 1));
        ASSERT_FALSE(path.empty());
        // "face" (v1) is a region, not an organ of a body system: the table files it under Other.
        if (names[i] == "face")
            EXPECT_EQ(path.front(), "Other structures");
        else
            EXPECT_TRUE(kSystems.count(path.front())) << "lands in '" << path.front() << "'";
        const AnatomyLabel* label = anatomy.findLabel(static_cast<std::int64_t>(i + 1));
        ASSERT_NE(label, nullptr);
        EXPECT_EQ(label->defaultCaption(), ves::captionForClass(names[i]));
        EXPECT_TRUE(label->color.has_value());
        const std::vector<std::string> synonyms = label->allSynonyms();
        EXPECT_NE(std::find(synonyms.begin(), synonyms.end(), names[i]), synonyms.end());
    }
}

float colorDistance(const glm::vec3& a, const glm::vec3& b)
{
    return glm::length(a - b);
}

} // namespace

TEST(TotalSegmentator, TableCoversTheRealClassList)
{
    if (!std::filesystem::exists(kRealClasses))
        GTEST_SKIP() << "real data absent: " << kRealClasses << " (see shared/data/README.md)";
    const std::vector<SegmentClass> classes = ves::readClassListFile(kRealClasses);
    ASSERT_EQ(classes.size(), 104u);
    for (std::size_t i = 0; i < classes.size(); ++i) {
        EXPECT_TRUE(ves::isKnownTotalSegmentatorClass(classes[i].name)) << classes[i].id << " " << classes[i].name;
        // The real file uses the v1 scheme: same ids and names as the hard-coded list.
        EXPECT_EQ(classes[i].id, static_cast<std::int64_t>(i + 1));
        EXPECT_EQ(classes[i].name, kV1Classes[i]);
    }
}

TEST(TotalSegmentator, TableKnowsEveryV1ClassInABodySystem)
{
    expectAllInSystems(kV1Classes, 104);
}

TEST(TotalSegmentator, TableKnowsEveryV2ClassInABodySystem)
{
    expectAllInSystems(kV2Classes, 117);
}

TEST(TotalSegmentator, TableLookupIgnoresCaseBlanksAndMaskSuffix)
{
    EXPECT_TRUE(ves::isKnownTotalSegmentatorClass("Vertebrae_l3"));
    EXPECT_TRUE(ves::isKnownTotalSegmentatorClass(" kidney_left.nii.gz "));
    EXPECT_TRUE(ves::isKnownTotalSegmentatorClass("liver.nii"));
    EXPECT_FALSE(ves::isKnownTotalSegmentatorClass("kidney"));
    EXPECT_FALSE(ves::isKnownTotalSegmentatorClass(""));
}

TEST(TotalSegmentator, TableColoursAreAllDistinct)
{
    std::vector<std::string> all = kV1Classes;
    for (const std::string& n : kV2Classes)
        if (std::find(all.begin(), all.end(), n) == all.end())
            all.push_back(n);
    const Anatomy anatomy = ves::buildTotalSegmentatorAnatomy(numbered(all));
    std::vector<glm::vec3> colors;
    anatomy.forEachLabel([&](const AnatomyLabel& l) { colors.push_back(*l.color); });
    ASSERT_EQ(colors.size(), all.size());
    for (std::size_t i = 0; i < colors.size(); ++i)
        for (std::size_t j = i + 1; j < colors.size(); ++j)
            EXPECT_GT(colorDistance(colors[i], colors[j]), 0.5f / 255.0f)
                << anatomy.findLabel(static_cast<std::int64_t>(i + 1))->defaultCaption() << " / "
                << anatomy.findLabel(static_cast<std::int64_t>(j + 1))->defaultCaption();
}

TEST(TotalSegmentator, CaptionsFromTheTable)
{
    EXPECT_EQ(ves::captionForClass("vertebrae_L3"), "Vertebra L3");
    EXPECT_EQ(ves::captionForClass("rib_left_7"), "Rib 7 (left)");
    EXPECT_EQ(ves::captionForClass("kidney_left"), "Kidney (left)");
    EXPECT_EQ(ves::captionForClass("gluteus_maximus_right"), "Gluteus maximus (right)");
    EXPECT_EQ(ves::captionForClass("portal_vein_and_splenic_vein"), "Portal and splenic vein");
    EXPECT_EQ(ves::captionForClass("liver"), "Liver");
}

TEST(TotalSegmentator, CaptionsGeneratedForUnknownNames)
{
    EXPECT_EQ(ves::captionForClass("vertebrae_T13"), "Vertebra T13");
    EXPECT_EQ(ves::captionForClass("rib_right_13"), "Rib 13 (right)");
    EXPECT_EQ(ves::captionForClass("gluteus_profundus_left"), "Gluteus profundus (left)");
    EXPECT_EQ(ves::captionForClass("left_kidney_cortex"), "Kidney cortex (left)");
    EXPECT_EQ(ves::captionForClass("IVC_filter"), "IVC filter");
    EXPECT_EQ(ves::captionForClass("LIVER_LESION"), "Liver lesion");
    EXPECT_EQ(ves::captionForClass("lesion__2"), "Lesion 2");
    EXPECT_EQ(ves::captionForClass("42"), "Structure 42");
    EXPECT_EQ(ves::captionForClass("left_right_thing"), "Left right thing");
    EXPECT_EQ(ves::captionForClass("tumour.nii.gz"), "Tumour");
    EXPECT_EQ(ves::captionForClass(""), "Unnamed structure");
    EXPECT_EQ(ves::captionForClass("__"), "Unnamed structure");
    EXPECT_FALSE(ves::captionForClass("left").empty());
    EXPECT_EQ(ves::captionForClass("n\xC3\xA4rv_left"), "N\xC3\xA4rv (left)"); // UTF-8 passes through
}

TEST(TotalSegmentator, ClassListParsesTabsSpacesCommentsAndExtraColumns)
{
    const std::vector<SegmentClass> c = ves::parseClassList("# TotalSegmentator classes\n"
                                                            "\n"
                                                            "1\tspleen\t9632\n"
                                                            "2 kidney_right 6854\n"
                                                            "   3   kidney_left\n"
                                                            "0\tbackground\n"
                                                            "5\tleft lobe of liver\textra\n",
                                                            "list.txt");
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[0].id, 1);
    EXPECT_EQ(c[0].name, "spleen");
    EXPECT_EQ(c[1].id, 2);
    EXPECT_EQ(c[1].name, "kidney_right");
    EXPECT_EQ(c[2].id, 3);
    EXPECT_EQ(c[2].name, "kidney_left");
    EXPECT_EQ(c[3].id, 5);
    EXPECT_EQ(c[3].name, "left lobe of liver");
}

TEST(TotalSegmentator, ClassListHandlesCrlfBomAndHeader)
{
    const std::vector<SegmentClass> c =
        ves::parseClassList("\xEF\xBB\xBF# comment\r\nid\tname\tvoxels\r\n1\tspleen\t10\r\n\r\n2\tliver\r\n", "l.tsv");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].name, "spleen");
    EXPECT_EQ(c[1].id, 2);
    EXPECT_EQ(c[1].name, "liver");
}

TEST(TotalSegmentator, ClassListReportsMalformedLinesWithLineNumbers)
{
    expectLoadError([] { ves::parseClassList("1\tspleen\n# note\nx\tliver\n", "list.txt"); },
                    {"list.txt:3:", "'x'", "integer"});
    expectLoadError([] { ves::parseClassList("id\tname\nname\tid\n1\tspleen\n", "list.txt"); }, {"list.txt:2:"});
    expectLoadError([] { ves::parseClassList("1\tspleen\n2\n", "list.txt"); }, {"list.txt:2:", "no name"});
    expectLoadError([] { ves::parseClassList("1\tspleen\n2\t\t7\n", "list.txt"); }, {"list.txt:2:", "no name"});
    expectLoadError([] { ves::parseClassList("1\tspleen\r\n\r\n1\tliver\r\n", "list.txt"); },
                    {"list.txt:3:", "twice", "line 1", "spleen", "liver"});
    expectLoadError([] { ves::parseClassList("1\tspleen\n-4\tliver\n", "list.txt"); }, {"list.txt:2:", "negative"});
    expectLoadError([] { ves::parseClassList("-4\tliver\n", "list.txt"); }, {"list.txt:1:", "negative"});
    expectLoadError([] { ves::parseClassList("99999999999999999999\tliver\n", "list.txt"); },
                    {"list.txt:1:", "out of range"});
    expectLoadError([] { ves::parseClassList("1.5\tliver\n2\tspleen\n3.0\tcolon\n", "list.txt"); },
                    {"list.txt:3:", "'3.0'"});
    expectLoadError([] { ves::parseClassList("# only a comment\n\n", "empty.txt"); }, {"empty.txt", "no classes"});
    expectLoadError([] { ves::parseClassList("", "empty.txt"); }, {"empty.txt", "no classes"});
}

TEST(TotalSegmentator, ClassListReadsFilesAndNamesMissingOnes)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ves_totalseg_test";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / "classes.txt";
    {
        std::ofstream out(file, std::ios::binary);
        out << "label\tname\r\n7\taorta\r\n";
    }
    const std::vector<SegmentClass> c = ves::readClassListFile(file);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].id, 7);
    EXPECT_EQ(c[0].name, "aorta");
    {
        std::ofstream out(file, std::ios::binary);
        out << "7\taorta\n7\tliver\n";
    }
    expectLoadError([&] { ves::readClassListFile(file); }, {file.string() + ":2:"});

    const std::filesystem::path missing = dir / "no_such_classes.txt";
    expectLoadError([&] { ves::readClassListFile(missing); }, {missing.string(), "not found"});
    expectLoadError([&] { ves::readClassListFile(dir); }, {dir.string(), "folder"});
    std::filesystem::remove_all(dir);
}

TEST(TotalSegmentator, ExtensionParsesCaretLabelTable)
{
    std::string xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<CaretExtension>
  <Date><![CDATA[2024-01-01T00:00:00]]></Date>
  <VolumeInformation Index="0">
    <LabelTable>
      <Label Key="0" Red="0" Green="0" Blue="0" Alpha="0"><![CDATA[background]]></Label>
      <Label Key="1" Red="1" Green="0" Blue="0" Alpha="1"><![CDATA[spleen]]></Label>
      <Label Key="2" Red="0" Green="1" Blue="0" Alpha="1">
        <![CDATA[ kidney_right ]]>
      </Label>
      <Label Key=" 3 " Red="0" Green="0" Blue="1" Alpha="1">kidney_left</Label>
    </LabelTable>
  </VolumeInformation>
</CaretExtension>)";
    xml.append(7, '\0'); // extensions are padded to 16 bytes
    const std::vector<SegmentClass> c = ves::parseTotalSegmentatorExtension(xml, "seg.nii.gz");
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c[0].id, 1);
    EXPECT_EQ(c[0].name, "spleen");
    EXPECT_EQ(c[1].id, 2);
    EXPECT_EQ(c[1].name, "kidney_right");
    EXPECT_EQ(c[2].id, 3);
    EXPECT_EQ(c[2].name, "kidney_left");
}

TEST(TotalSegmentator, ExtensionRejectsMalformedOrMissingTables)
{
    expectLoadError(
        [] {
            ves::parseTotalSegmentatorExtension("<CaretExtension><LabelTable><Label Key=\"1\">spleen", "seg.nii.gz");
        },
        {"seg.nii.gz", "not valid XML"});
    expectLoadError([] { ves::parseTotalSegmentatorExtension("not xml at all", "seg.nii.gz"); }, {"seg.nii.gz"});
    expectLoadError([] { ves::parseTotalSegmentatorExtension(std::string(16, '\0'), "seg.nii.gz"); },
                    {"seg.nii.gz", "empty"});
    expectLoadError(
        [] { ves::parseTotalSegmentatorExtension("<CaretExtension><Date>x</Date></CaretExtension>", "seg.nii.gz"); },
        {"seg.nii.gz", "no TotalSegmentator label table"});
    expectLoadError([] { ves::parseTotalSegmentatorExtension("<L><Label Key=\"0\">background</Label></L>", "s.nii"); },
                    {"s.nii", "no TotalSegmentator label table"});
    expectLoadError([] { ves::parseTotalSegmentatorExtension("<L>\n<Label Key=\"one\">spleen</Label></L>", "s.nii"); },
                    {"s.nii:2:", "Key=\"one\""});
    expectLoadError(
        [] {
            ves::parseTotalSegmentatorExtension("<L><Label Key=\"1\">a</Label><Label Key=\"1\">b</Label></L>", "s.nii");
        },
        {"s.nii", "twice"});
}

TEST(TotalSegmentator, AnatomyGroupsVertebraeUnderTheVertebralColumn)
{
    const Anatomy anatomy = ves::buildTotalSegmentatorAnatomy(numbered(kV1Classes));
    EXPECT_EQ(anatomy.root.defaultName(), "Body");
    EXPECT_EQ(pathOf(anatomy, 20), (std::vector<std::string>{"Skeletal system", "Vertebral column"})); // L3
    EXPECT_EQ(pathOf(anatomy, 64), (std::vector<std::string>{"Skeletal system", "Thoracic cage", "Ribs"}));
    EXPECT_EQ(pathOf(anatomy, 5), (std::vector<std::string>{"Digestive system"}));
    EXPECT_EQ(pathOf(anatomy, 3), (std::vector<std::string>{"Urinary system"}));

    // Display order follows the table (C1 first), not the ids (v1 numbers L5 first).
    const AnatomyGroup* skeletal = childNamed(anatomy.root, "Skeletal system");
    ASSERT_NE(skeletal, nullptr);
    const AnatomyGroup* column = childNamed(*skeletal, "Vertebral column");
    ASSERT_NE(column, nullptr);
    ASSERT_FALSE(column->labels.empty());
    EXPECT_EQ(column->labels.front().defaultCaption(), "Vertebra C1");

    const AnatomyLabel* kidney = anatomy.findLabel(3);
    ASSERT_NE(kidney, nullptr);
    EXPECT_EQ(kidney->defaultCaption(), "Kidney (left)");
    EXPECT_EQ(kidney->caption.at("la"), "Ren sinister");
    // The description of the text table (TotalSegmentatorTextTest checks all of them).
    EXPECT_EQ(kidney->info.at("").rfind("The left kidney lies retroperitoneally", 0), 0u);
    EXPECT_EQ(kidney->synonyms.at("").front(), "kidney_left");
    EXPECT_EQ(childNamed(anatomy.root, "Urinary system")->name.at("la"), "Systema urinarium");
}

TEST(TotalSegmentator, AnatomyGivesRealClassesDistinctColours)
{
    if (!std::filesystem::exists(kRealClasses))
        GTEST_SKIP() << "real data absent: " << kRealClasses << " (see shared/data/README.md)";
    // The 58 classes with voxels in the real label map (third column > 0).
    std::ifstream in(kRealClasses);
    std::string header, name;
    std::getline(in, header);
    std::int64_t id = 0, voxels = 0;
    std::vector<SegmentClass> present;
    while (in >> id >> name >> voxels)
        if (voxels > 0)
            present.push_back({id, name});
    ASSERT_EQ(present.size(), 58u);
    const Anatomy anatomy = ves::buildTotalSegmentatorAnatomy(present);
    ASSERT_EQ(anatomy.labelCount(), 58u);
    for (std::size_t i = 0; i < present.size(); ++i)
        for (std::size_t j = i + 1; j < present.size(); ++j) {
            const AnatomyLabel* a = anatomy.findLabel(present[i].id);
            const AnatomyLabel* b = anatomy.findLabel(present[j].id);
            ASSERT_TRUE(a && b && a->color && b->color);
            EXPECT_GT(colorDistance(*a->color, *b->color), 5.0f / 255.0f)
                << present[i].name << " / " << present[j].name;
        }
}

TEST(TotalSegmentator, AnatomyPutsUnknownClassesInOtherStructures)
{
    const Anatomy anatomy = ves::buildTotalSegmentatorAnatomy(
        {{0, "background"}, {5, "liver"}, {200, "tumour_left"}, {201, "lesion"}, {202, ""}});
    EXPECT_EQ(anatomy.labelCount(), 4u);
    EXPECT_EQ(anatomy.findLabel(0), nullptr);
    // Empty systems are omitted: only the liver's system and the unknown bucket remain.
    ASSERT_EQ(anatomy.root.groups.size(), 2u);
    EXPECT_EQ(anatomy.root.groups[0].defaultName(), "Digestive system");
    EXPECT_EQ(anatomy.root.groups[1].defaultName(), "Other structures");

    const AnatomyLabel* tumour = anatomy.findLabel(200);
    ASSERT_NE(tumour, nullptr);
    EXPECT_EQ(pathOf(anatomy, 200), (std::vector<std::string>{"Other structures"}));
    EXPECT_EQ(tumour->defaultCaption(), "Tumour (left)");
    ASSERT_TRUE(tumour->color.has_value());
    EXPECT_EQ(*tumour->color, ves::distinctColor(0));
    EXPECT_EQ(*anatomy.findLabel(201)->color, ves::distinctColor(1));
    EXPECT_EQ(anatomy.findLabel(202)->defaultCaption(), "Structure 202");
}

TEST(TotalSegmentator, AnatomyRejectsDuplicateAndNegativeIds)
{
    expectLoadError([] { ves::buildTotalSegmentatorAnatomy({{1, "spleen"}, {1, "liver"}}); }, {"1", "twice"});
    expectLoadError([] { ves::buildTotalSegmentatorAnatomy({{-1, "spleen"}}); }, {"-1", "negative"});
}
