// Tests of the TotalSegmentator teaching texts (issue 17): every v1 and v2 class and every group
// has an English description for a first-year student, Latin (where TA2 has a term), Swedish and
// German captions and synonyms; the text table's format errors are named; and the liver of a
// TotalSegmentator data set gets its description through the loading path of the app.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "AnatomyTextChecks.hpp"
#include "TestUtil.hpp"
#include "TotalSegmentatorClassNames.hpp"
#include "core/Error.hpp"
#include "core/Resources.hpp"
#include "core/io/Dataset.hpp"
#include "core/io/TotalSegmentator.hpp"
#include "core/io/TotalSegmentatorText.hpp"

using namespace ves;
using namespace ves::test;

namespace {

// Classes for which Terminologia Anatomica has no term (findings, not anatomy): their Latin is
// empty on purpose.
const std::set<std::string> kNoLatinTerm = {"kidney_cyst_left", "kidney_cyst_right"};

// The v1 and v2 classes, each once: 124 names.
std::vector<std::string> allClasses()
{
    std::vector<std::string> all = kV1Classes;
    for (const std::string& n : kV2Classes)
        if (std::find(all.begin(), all.end(), n) == all.end())
            all.push_back(n);
    return all;
}

std::vector<SegmentClass> numbered(const std::vector<std::string>& names)
{
    std::vector<SegmentClass> classes;
    for (std::size_t i = 0; i < names.size(); ++i)
        classes.push_back({static_cast<std::int64_t>(i + 1), names[i]});
    return classes;
}

// The text in exactly `lang`, without falling back to English (unlike ves::localized).
std::string localizedOrEmpty(const LocalizedText& text, const std::string& lang)
{
    const auto it = text.find(lang);
    return it == text.end() ? std::string() : it->second;
}

void forEachGroup(const AnatomyGroup& group, const std::function<void(const AnatomyGroup&)>& visit)
{
    visit(group);
    for (const AnatomyGroup& child : group.groups)
        forEachGroup(child, visit);
}

// The name of the group holding label `id`, or empty.
std::string systemOf(const Anatomy& anatomy, std::int64_t id)
{
    for (const AnatomyGroup& system : anatomy.root.groups) {
        bool found = false;
        forEachGroup(system, [&](const AnatomyGroup& g) {
            for (const AnatomyLabel& l : g.labels)
                found = found || l.id == id;
        });
        if (found)
            return system.defaultName();
    }
    return {};
}

void expectLoadError(const std::function<void()>& f, const std::vector<std::string>& parts)
{
    try {
        f();
        ADD_FAILURE() << "no LoadError";
    } catch (const LoadError& e) {
        for (const std::string& p : parts)
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << "'" << p << "' not in: " << e.what();
    }
}

} // namespace

TEST(TotalSegmentatorText, AllV1AndV2ClassesAreCovered)
{
    const std::vector<std::string> all = allClasses();
    ASSERT_EQ(all.size(), 124u);
    for (const std::string& name : all)
        EXPECT_TRUE(totalSegmentatorTexts().classes.count(name)) << name << " has no row in the text table";
    EXPECT_EQ(totalSegmentatorTexts().classes.size(), 124u) << "the text table describes classes beyond v1 and v2";
}

TEST(TotalSegmentatorText, EveryClassHasADescriptionForAStudent)
{
    const std::vector<std::string> all = allClasses();
    const Anatomy anatomy = buildTotalSegmentatorAnatomy(numbered(all));
    std::map<std::string, std::string> seen; // description -> class
    for (std::size_t i = 0; i < all.size(); ++i) {
        SCOPED_TRACE(all[i]);
        const AnatomyLabel* label = anatomy.findLabel(static_cast<std::int64_t>(i + 1));
        ASSERT_NE(label, nullptr);
        ASSERT_TRUE(label->info.count(""));
        const std::string& info = label->info.at("");
        EXPECT_GE(info.size(), 80u) << info;
        const std::string system = systemOf(anatomy, label->id);
        EXPECT_NE(info.rfind(system, 0), 0u) << "begins with its system '" << system << "': " << info;
        EXPECT_GE(sentenceCount(info), 2) << info;
        EXPECT_LE(sentenceCount(info), 4) << info;
        EXPECT_NE(info.find("CT"), std::string::npos) << "says nothing about CT: " << info;
        const auto [it, inserted] = seen.emplace(info, all[i]);
        EXPECT_TRUE(inserted) << "same text as " << it->second;
    }
}

TEST(TotalSegmentatorText, EveryClassHasLatinSwedishAndGermanNames)
{
    const std::vector<std::string> all = allClasses();
    const Anatomy anatomy = buildTotalSegmentatorAnatomy(numbered(all));
    for (std::size_t i = 0; i < all.size(); ++i) {
        SCOPED_TRACE(all[i]);
        const AnatomyLabel* label = anatomy.findLabel(static_cast<std::int64_t>(i + 1));
        ASSERT_NE(label, nullptr);
        if (kNoLatinTerm.count(all[i])) {
            EXPECT_FALSE(label->caption.count("la")) << "has a Latin name, but is listed as having no TA2 term";
        } else {
            EXPECT_FALSE(localizedOrEmpty(label->caption, "la").empty());
        }
        for (const std::string lang : {"sv", "de"}) {
            EXPECT_FALSE(localizedOrEmpty(label->caption, lang).empty()) << "no caption in " << lang;
            ASSERT_TRUE(label->synonyms.count(lang)) << "no synonyms in " << lang;
            EXPECT_FALSE(label->synonyms.at(lang).empty());
        }
    }
}

TEST(TotalSegmentatorText, CaptionsAreUniqueWithinEachLanguage)
{
    const std::vector<std::string> all = allClasses();
    const Anatomy anatomy = buildTotalSegmentatorAnatomy(numbered(all));
    for (const std::string lang : {"", "la", "sv", "de"}) {
        std::map<std::string, std::int64_t> owner;
        anatomy.forEachLabel([&](const AnatomyLabel& l) {
            const auto it = l.caption.find(lang);
            if (it == l.caption.end())
                return;
            const auto [o, inserted] = owner.emplace(it->second, l.id);
            EXPECT_TRUE(inserted) << "'" << it->second << "' (" << lang << ") names labels " << o->second << " and "
                                  << l.id;
        });
    }
}

TEST(TotalSegmentatorText, EveryGroupHasNamesAndADescription)
{
    const Anatomy anatomy = buildTotalSegmentatorAnatomy(numbered(allClasses()));
    // A class the table does not know brings the group "Other structures" (face does too).
    int groups = 0;
    forEachGroup(anatomy.root, [&](const AnatomyGroup& g) {
        SCOPED_TRACE(g.defaultName());
        ++groups;
        ASSERT_TRUE(g.info.count(""));
        EXPECT_GE(g.info.at("").size(), 80u) << g.info.at("");
        for (const std::string lang : {"sv", "de"})
            EXPECT_FALSE(localizedOrEmpty(g.name, lang).empty()) << "no name in " << lang;
        if (g.defaultName() != "Other structures") {
            EXPECT_FALSE(localizedOrEmpty(g.name, "la").empty());
        }
    });
    EXPECT_GE(groups, 20);
}

TEST(TotalSegmentatorText, TablesAreValidUtf8)
{
    for (const char* file : {"totalsegmentator_text.tsv", "totalsegmentator_classes.tsv", "phantom.xml"}) {
        const std::string_view text = anatomyResource(file);
        EXPECT_FALSE(text.empty()) << file << " is not embedded";
        EXPECT_TRUE(isValidUtf8(text)) << file;
    }
    EXPECT_FALSE(isValidUtf8("Leber \xC3"));             // truncated sequence
    EXPECT_FALSE(isValidUtf8("\xC0\xAF"));               // overlong '/'
    EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));           // surrogate
    EXPECT_TRUE(isValidUtf8("Zwölffingerdarm, Mjälte")); // UTF-8 source text
}

TEST(TotalSegmentatorText, GermanAndSwedishFollowTheLanguage)
{
    const Anatomy anatomy = buildTotalSegmentatorAnatomy({{5, "liver"}, {3, "kidney_left"}});
    const AnatomyLabel* liver = anatomy.findLabel(5);
    ASSERT_NE(liver, nullptr);
    EXPECT_EQ(localized(liver->caption, "de"), "Leber");
    EXPECT_EQ(localized(liver->caption, "sv"), "Lever");
    EXPECT_EQ(localized(liver->caption, "la"), "Hepar");
    EXPECT_EQ(localized(liver->caption, ""), "Liver");
    // No German description: the English one is shown.
    EXPECT_EQ(localized(liver->info, "de"), liver->info.at(""));
    const AnatomyLabel* kidney = anatomy.findLabel(3);
    ASSERT_NE(kidney, nullptr);
    EXPECT_EQ(localized(kidney->caption, "de"), "Niere (links)");
    const std::vector<std::string>& german = kidney->synonyms.at("de");
    EXPECT_NE(std::find(german.begin(), german.end(), "Linke Niere"), german.end());
    // Group names follow too.
    ASSERT_FALSE(anatomy.root.groups.empty());
    EXPECT_EQ(localized(anatomy.root.groups[0].name, "de"), "Verdauungssystem");
}

TEST(TotalSegmentatorText, FormatErrorsNameTheLineAndTheFix)
{
    const auto parse = [](const std::string& text) { return parseTotalSegmentatorTexts(text, "t.tsv"); };
    expectLoadError([&] { parse("liver\tdeutsch\tLeber\t\t\n"); }, {"t.tsv:1", "deutsch", "lower-case"});
    expectLoadError([&] { parse("# c\nliver\tde\tLeber\t\t\nliver\tde\tLeber2\t\t\n"); },
                    {"t.tsv:3", "second row", "line 2"});
    expectLoadError([&] { parse("liver\ten\tLiver\t\tText.\n"); },
                    {"t.tsv:1", "English caption", "totalsegmentator_classes.tsv"});
    expectLoadError([&] { parse("liver\tde\tLeber\t\t\textra\n"); }, {"t.tsv:1", "5 tab-separated", "found 6"});
    expectLoadError([&] { parse("\tde\tLeber\n"); }, {"t.tsv:1", "key is empty"});
    expectLoadError([&] { parse("liver\n"); }, {"t.tsv:1", "found 1"});
    // Trailing empty columns may be missing; synonyms split at ';'.
    const TotalSegmentatorTexts t = parse("liver\tde\tLeber\tHepar; Jecur \ngroup:Body\tde\tKörper\n");
    EXPECT_EQ(t.classes.at("liver").caption.at("de"), "Leber");
    EXPECT_EQ(t.classes.at("liver").synonyms.at("de"), (std::vector<std::string>{"Hepar", "Jecur"}));
    EXPECT_EQ(t.groups.at("Body").caption.at("de"), "Körper");
}

TEST(TotalSegmentatorText, KeysMustNameClassesAndGroupsOfTheTable)
{
    EXPECT_NO_THROW(checkTotalSegmentatorTextKeys(totalSegmentatorTexts()));
    expectLoadError(
        [] { checkTotalSegmentatorTextKeys(parseTotalSegmentatorTexts("# x\nlivr\tde\tLeber\n", "t.tsv")); },
        {"totalsegmentator_text.tsv:2", "'livr'", "class name"});
    expectLoadError([] { checkTotalSegmentatorTextKeys(parseTotalSegmentatorTexts("Liver\tde\tLeber\n", "t.tsv")); },
                    {"'Liver'", "exactly"});
    expectLoadError(
        [] { checkTotalSegmentatorTextKeys(parseTotalSegmentatorTexts("group:Organs\tde\tOrgane\n", "t.tsv")); },
        {"group 'Organs'", "not a system or subgroup"});
}

// The liver through loadDataset, as the app and the CLI load data: a label map with a class list,
// a folder of one-structure masks (v1 and v2 name the liver the same), and the real CT.
TEST(TotalSegmentatorText, LiverOfATotalSegmentatorDataSetGetsItsDescription)
{
    const std::string expectedStart = "The largest internal organ, filling the right upper abdomen";
    TempDir dir;
    VolumeGrid g;
    g.dims = {4, 3, 2};
    g.voxelToWorld = glm::dmat4(1.0);
    writeVolume(rampVolume(g.dims, g.voxelToWorld), dir / "ct.nii");
    std::vector<std::int64_t> raw(24, 0);
    raw[0] = raw[1] = 5;
    raw[2] = 1;
    writeLabelMap(makeLabelMap(g, ScalarType::UInt8, raw, "t"), dir / "seg.nii");
    writeText(dir / "classes.tsv", "1\tspleen\n5\tliver\n");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "seg.nii";
    spec.classes = dir / "classes.tsv";
    Diagnostics d;
    const Dataset withList = loadDataset(spec, d);
    ASSERT_NE(withList.anatomy.findLabel(5), nullptr);
    EXPECT_EQ(withList.anatomy.findLabel(5)->info.at("").rfind(expectedStart, 0), 0u);
    EXPECT_EQ(localized(withList.anatomy.findLabel(5)->caption, "de"), "Leber");

    std::filesystem::create_directories(dir / "masks");
    std::vector<std::int64_t> liverMask(24, 0);
    liverMask[4] = 1;
    writeLabelMap(makeLabelMap(g, ScalarType::UInt8, liverMask, "m"), dir / "masks" / "liver.nii.gz");
    DatasetSpec masks;
    masks.ct = dir / "ct.nii";
    masks.labels = dir / "masks";
    const Dataset fromMasks = loadDataset(masks, d);
    ASSERT_EQ(fromMasks.anatomy.labelCount(), 1u);
    const AnatomyLabel* liver = fromMasks.anatomy.findLabel(1);
    ASSERT_NE(liver, nullptr);
    EXPECT_EQ(liver->info.at("").rfind(expectedStart, 0), 0u);

    if (!std::filesystem::exists(realDataDir() / "ct.nii.gz"))
        GTEST_SKIP() << "real data not found at " << realDataDir() << " (the real data set is optional)";
    const Dataset real = loadDataset(realCtSpec(), d);
    const AnatomyLabel* realLiver = nullptr;
    real.anatomy.forEachLabel([&](const AnatomyLabel& l) {
        if (l.defaultCaption() == "Liver")
            realLiver = &l;
    });
    ASSERT_NE(realLiver, nullptr);
    EXPECT_FALSE(realLiver->empty);
    EXPECT_EQ(realLiver->info.at("").rfind(expectedStart, 0), 0u);
}
