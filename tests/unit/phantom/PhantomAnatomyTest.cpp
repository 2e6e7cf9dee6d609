// Tests of the phantom's teaching texts (issue 17, anatomy/phantom.xml): every structure and group
// has an English description for a first-year student, Latin, Swedish and German names, and
// synonyms in Swedish and German.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>
#include <string>

#include "AnatomyTextChecks.hpp"
#include "core/Resources.hpp"
#include "core/model/Anatomy.hpp"

using namespace ves;
using namespace ves::test;

namespace {

Anatomy phantomAnatomy()
{
    return parseAnatomyXml(anatomyResource("phantom.xml"), "phantom.xml");
}

std::string exactly(const LocalizedText& text, const std::string& lang)
{
    const auto it = text.find(lang);
    return it == text.end() ? std::string() : it->second;
}

// Visits every group with the name of its parent ("" for the root).
void forEachGroup(const AnatomyGroup& group, const std::string& parent,
                  const std::function<void(const AnatomyGroup&, const std::string&)>& visit)
{
    visit(group, parent);
    for (const AnatomyGroup& child : group.groups)
        forEachGroup(child, group.defaultName(), visit);
}

} // namespace

TEST(PhantomAnatomy, EveryStructureHasADescriptionForAStudent)
{
    const Anatomy anatomy = phantomAnatomy();
    ASSERT_EQ(anatomy.labelCount(), 50u);
    std::set<std::string> groupNames;
    forEachGroup(anatomy.root, "",
                 [&](const AnatomyGroup& g, const std::string&) { groupNames.insert(g.defaultName()); });
    std::map<std::string, std::int64_t> seen; // description -> id
    anatomy.forEachLabel([&](const AnatomyLabel& l) {
        SCOPED_TRACE(l.defaultCaption());
        const std::string info = exactly(l.info, "");
        EXPECT_GE(info.size(), 80u) << info;
        EXPECT_FALSE(groupNames.count(info)) << "just a group name";
        EXPECT_GE(sentenceCount(info), 2) << info;
        EXPECT_LE(sentenceCount(info), 4) << info;
        EXPECT_NE(info.find("CT"), std::string::npos) << "says nothing about CT: " << info;
        const auto [it, inserted] = seen.emplace(info, l.id);
        EXPECT_TRUE(inserted) << "same text as label " << it->second;
    });
}

TEST(PhantomAnatomy, EveryStructureHasLatinSwedishAndGermanNames)
{
    const Anatomy anatomy = phantomAnatomy();
    anatomy.forEachLabel([&](const AnatomyLabel& l) {
        SCOPED_TRACE(l.defaultCaption());
        for (const std::string lang : {"la", "sv", "de"})
            EXPECT_FALSE(exactly(l.caption, lang).empty()) << "no caption in " << lang;
        for (const std::string lang : {"sv", "de"}) {
            ASSERT_TRUE(l.synonyms.count(lang)) << "no synonyms in " << lang;
            EXPECT_FALSE(l.synonyms.at(lang).empty());
        }
    });
    const std::vector<std::string> languages = anatomy.languages();
    EXPECT_EQ(languages, (std::vector<std::string>{"", "de", "la", "sv"}));
}

TEST(PhantomAnatomy, CaptionsAreUniqueWithinEachLanguage)
{
    const Anatomy anatomy = phantomAnatomy();
    for (const std::string lang : {"", "la", "sv", "de"}) {
        std::map<std::string, std::int64_t> owner;
        anatomy.forEachLabel([&](const AnatomyLabel& l) {
            const std::string caption = exactly(l.caption, lang);
            const auto [o, inserted] = owner.emplace(caption, l.id);
            EXPECT_TRUE(inserted) << "'" << caption << "' (" << lang << ") names labels " << o->second << " and "
                                  << l.id;
        });
    }
}

TEST(PhantomAnatomy, EveryGroupHasNamesAndADescription)
{
    const Anatomy anatomy = phantomAnatomy();
    int groups = 0;
    forEachGroup(anatomy.root, "", [&](const AnatomyGroup& g, const std::string& parent) {
        SCOPED_TRACE(g.defaultName());
        ++groups;
        const std::string info = exactly(g.info, "");
        EXPECT_GE(info.size(), 80u) << info;
        EXPECT_NE(info, parent);
        for (const std::string lang : {"la", "sv", "de"})
            EXPECT_FALSE(exactly(g.name, lang).empty()) << "no name in " << lang;
    });
    EXPECT_EQ(groups, 16);
}
