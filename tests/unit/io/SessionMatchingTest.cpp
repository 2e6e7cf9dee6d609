// Sessions applied to other data: structures are matched by name (default caption,
// then localized captions and synonyms), never by label value; structures the data lacks are
// named in the warning; sessions without names (older versions) still apply by label value.
#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/io/SessionFile.hpp"

using namespace ves;
using namespace ves::test;

namespace {

AnatomyLabel label(std::int64_t id, const std::string& caption, std::vector<std::string> synonyms = {})
{
    AnatomyLabel l;
    l.id = id;
    l.caption[""] = caption;
    l.synonyms[""] = std::move(synonyms);
    return l;
}

// A data set with the given (label value, caption) structures, each present in its label map.
struct Data {
    Anatomy anatomy;
    Scene scene;
    int segment(const std::string& caption) const
    {
        int found = -1;
        anatomy.forEachLabel([&](const AnatomyLabel& l) {
            if (l.defaultCaption() == caption)
                found = scene.segmentOfLabel(l.id);
        });
        return found;
    }
};

Data makeData(const std::vector<AnatomyLabel>& labels, const std::vector<std::int64_t>& absent = {})
{
    Data d;
    AnatomyGroup group;
    group.name[""] = "Organs";
    std::vector<std::int64_t> values{0};
    for (const AnatomyLabel& l : labels) {
        group.labels.push_back(l);
        if (std::find(absent.begin(), absent.end(), l.id) == absent.end())
            values.push_back(l.id);
    }
    d.anatomy.root.groups.push_back(group);
    VolumeGrid g;
    g.dims = {static_cast<int>(values.size()), 1, 1};
    const LabelMap map = makeLabelMap(g, ScalarType::UInt16, values, "m");
    reconcileAnatomyWithLabels(d.anatomy, map);
    d.scene = Scene::forData(&map, d.anatomy);
    return d;
}

} // namespace

TEST(SessionMatching, StructuresAreMatchedByNameNotByLabelValue)
{
    // Saved where the liver is 5 and the spleen 7 ...
    Data saved = makeData({label(5, "Liver"), label(7, "Spleen"), label(9, "Brain")});
    saved.scene.segments[static_cast<std::size_t>(saved.segment("Liver"))].visibility = SegmentVisibility::Ghosted;
    saved.scene.segments[static_cast<std::size_t>(saved.segment("Liver"))].importance = 6.0;
    saved.scene.segments[static_cast<std::size_t>(saved.segment("Spleen"))].visibility = SegmentVisibility::Hidden;
    saved.scene.segments[0].visibility = SegmentVisibility::Hidden;
    saved.scene.selectedSegment = saved.segment("Spleen");
    const std::string json = writeSessionJson(saved.scene, &saved.anatomy);
    EXPECT_NE(json.find("\"name\": \"Liver\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"selected_name\": \"Spleen\""), std::string::npos) << json;

    // ... opened where the spleen is 5 and the liver 1 (captioned in capitals here), with no brain.
    Data other = makeData({label(1, "LIVER"), label(5, "Spleen"), label(7, "Kidney")});
    Diagnostics d;
    applySessionJson(other.scene, json, "lesson.json", d, &other.anatomy);
    const auto& seg = other.scene.segments;
    EXPECT_EQ(seg[static_cast<std::size_t>(other.segment("LIVER"))].visibility, SegmentVisibility::Ghosted);
    EXPECT_EQ(seg[static_cast<std::size_t>(other.segment("LIVER"))].importance, 6.0);
    EXPECT_EQ(seg[static_cast<std::size_t>(other.segment("Spleen"))].visibility, SegmentVisibility::Hidden);
    // Label 7 was the spleen in the session; here it is the kidney, which the session never named.
    EXPECT_EQ(seg[static_cast<std::size_t>(other.segment("Kidney"))].visibility, SegmentVisibility::Visible);
    EXPECT_EQ(seg[0].visibility, SegmentVisibility::Hidden); // the unlabelled tissue by value, 0 everywhere
    EXPECT_EQ(other.scene.selectedSegment, other.segment("Spleen"));
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("lesson.json"), std::string::npos) << d.warnings[0];
    EXPECT_NE(d.warnings[0].find("structure Brain is not in the loaded data"), std::string::npos) << d.warnings[0];
}

TEST(SessionMatching, SynonymsAndOtherCaptionsMatchWhenNoDefaultCaptionDoes)
{
    Data saved = makeData({label(3, "Kidney left"), label(4, "Gallbladder")});
    saved.scene.segments[static_cast<std::size_t>(saved.segment("Kidney left"))].importance = 7.0;
    saved.scene.segments[static_cast<std::size_t>(saved.segment("Gallbladder"))].importance = 2.0;
    const std::string json = writeSessionJson(saved.scene, &saved.anatomy);
    // "Gallbladder" is another structure's synonym, and this data's own caption of a third: the
    // default caption wins.
    Data other = makeData(
        {label(10, "Left kidney", {"Kidney left"}), label(11, "Bile sac", {"gallbladder"}), label(12, "Gallbladder")});
    const double bileSacDefault = other.scene.segments[static_cast<std::size_t>(other.segment("Bile sac"))].importance;
    Diagnostics d;
    applySessionJson(other.scene, json, "s.json", d, &other.anatomy);
    EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
    EXPECT_EQ(other.scene.segments[static_cast<std::size_t>(other.segment("Left kidney"))].importance, 7.0);
    EXPECT_EQ(other.scene.segments[static_cast<std::size_t>(other.segment("Gallbladder"))].importance, 2.0);
    EXPECT_EQ(other.scene.segments[static_cast<std::size_t>(other.segment("Bile sac"))].importance, bileSacDefault);
}

TEST(SessionMatching, AStructureAbsentFromTheLabelMapIsNotMatched)
{
    Data saved = makeData({label(2, "Heart"), label(3, "Aorta")});
    saved.scene.segments[static_cast<std::size_t>(saved.segment("Heart"))].importance = 9.0;
    const std::string json = writeSessionJson(saved.scene, &saved.anatomy);
    Data other = makeData({label(2, "Aorta"), label(3, "Heart")}, {3}); // described, zero voxels
    const double aortaDefault = other.scene.segments[static_cast<std::size_t>(other.segment("Aorta"))].importance;
    Diagnostics d;
    applySessionJson(other.scene, json, "s.json", d, &other.anatomy);
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("structure Heart is"), std::string::npos) << d.warnings[0];
    // Label 2 (the session's heart) is this data's aorta: untouched.
    EXPECT_EQ(other.scene.segments[static_cast<std::size_t>(other.segment("Aorta"))].importance, aortaDefault);
}

TEST(SessionMatching, SessionsWithoutNamesApplyByLabelValue)
{
    Data data = makeData({label(4, "Liver"), label(9, "Spleen")});
    Diagnostics d;
    applySessionJson(data.scene,
                     R"({"version": 1, "selected_label": 9, "segments": [{"label": 4, "visibility": "ghosted"},
                         {"label": 77, "visibility": "hidden"}]})",
                     "old.json", d, &data.anatomy);
    EXPECT_EQ(data.scene.segments[static_cast<std::size_t>(data.segment("Liver"))].visibility,
              SegmentVisibility::Ghosted);
    EXPECT_EQ(data.scene.selectedSegment, data.segment("Spleen"));
    ASSERT_EQ(d.warnings.size(), 1u);
    EXPECT_NE(d.warnings[0].find("label 77 is not in the loaded data"), std::string::npos) << d.warnings[0];
    // A name that is not a string is an error, and changes nothing.
    const Scene before = data.scene;
    expectThrowsWith(
        [&] {
            applySessionJson(data.scene, R"({"version": 1, "segments": [{"label": 4, "name": 3}]})", "bad.json", d,
                             &data.anatomy);
        },
        {"bad.json", "segments[0].name", "must be a string"});
    EXPECT_EQ(data.scene.revision, before.revision);
}
