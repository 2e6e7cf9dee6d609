// The render-settings schema: every setting round-trips through a session file under its key, its
// defaults are RenderSettings{}'s (checked against values written out by hand here), command-line
// values outside the range or of the wrong form are refused with the option and the range and
// change nothing, and the generated usage names every option.
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/SessionFile.hpp"
#include "core/model/RenderSettingsSchema.hpp"

using namespace ves;

namespace {

std::vector<const SettingField*> allFields()
{
    std::vector<const SettingField*> fields;
    for (const SettingField& f : renderSettingFields())
        fields.push_back(&f);
    for (const SettingGroup& g : renderSettingGroups())
        for (const SettingField& f : g.members)
            fields.push_back(&f);
    return fields;
}

// A valid value other than the default: the top of the range, another choice, a grey.
void setOtherValue(const SettingField& f, RenderSettings& s)
{
    switch (f.kind) {
    case SettingKind::Number:
        f.set(s, f.get(s) == f.range.hi ? f.range.lo : f.range.hi);
        return;
    case SettingKind::Toggle:
        f.set(s, f.get(s) != 0.0 ? 0.0 : 1.0);
        return;
    case SettingKind::Choice:
        for (const SettingChoice& c : f.choices)
            if (c.value != static_cast<int>(f.get(s))) {
                f.set(s, c.value);
                return;
            }
        return;
    case SettingKind::Color:
        f.setColor(s, glm::vec3(0.25f, 0.5f, 0.75f));
        return;
    }
}

std::string allValues(const RenderSettings& s)
{
    std::string out;
    for (const SettingField* f : allFields())
        out += std::string(f->key) + "=" + f->valueText(s) + "\n";
    return out;
}

} // namespace

TEST(RenderSettingsSchema, KeysAndOptionsAreUniqueAndEveryEntryIsComplete)
{
    std::set<std::string> keys, options;
    for (const SettingField* f : allFields()) {
        EXPECT_FALSE(f->key.empty());
        EXPECT_FALSE(f->label.empty()) << f->key;
        EXPECT_NE(f->label.find('&'), std::string_view::npos) << f->key << ": the panel label needs a mnemonic";
        EXPECT_FALSE(f->help.empty()) << f->key;
        EXPECT_FALSE(f->metavar.empty()) << f->key;
        if (f->kind == SettingKind::Color) {
            EXPECT_TRUE(f->getColor && f->setColor) << f->key;
        } else {
            EXPECT_TRUE(f->get && f->set) << f->key;
        }
        if (f->kind == SettingKind::Toggle) {
            EXPECT_EQ(f->choices.size(), 2u) << f->key;
        }
        if (f->kind == SettingKind::Choice) {
            EXPECT_GE(f->choices.size(), 2u) << f->key;
        }
        if (f->kind == SettingKind::Number || f->kind == SettingKind::Color) {
            EXPECT_LT(f->range.lo, f->range.hi) << f->key;
        }
        if (!f->option.empty()) {
            EXPECT_TRUE(options.insert(std::string(f->option)).second) << f->option;
        }
    }
    for (const SettingField& f : renderSettingFields())
        EXPECT_TRUE(keys.insert(std::string(f.key)).second) << f.key;
    for (const SettingGroup& g : renderSettingGroups()) {
        EXPECT_TRUE(keys.insert(std::string(g.key)).second) << g.key;
        EXPECT_TRUE(options.insert(std::string(g.option)).second) << g.option;
        if (g.sessionArray) {
            EXPECT_EQ(g.members.size(), 3u) << g.key << ": the session reader reads arrays of three";
        }
        for (const SettingField& f : g.members)
            EXPECT_TRUE(f.option.empty()) << f.key << ": group members are set through the group's option";
    }
    EXPECT_EQ(allFields().size(), 29u); // every member of RenderSettings (Scene.hpp)
    EXPECT_THROW(renderSetting("no_such_setting"), std::out_of_range);
    EXPECT_THROW(renderSetting("weights.no_such_weight"), std::out_of_range);
}

TEST(RenderSettingsSchema, DefaultsAreThoseOfRenderSettings)
{
    // Written out by hand from Scene.hpp, not computed through the schema.
    EXPECT_EQ(renderSetting("shading").defaultText(), "blinn-phong");
    EXPECT_EQ(renderSetting("composition").defaultText(), "dvr");
    EXPECT_EQ(renderSetting("ert_threshold").defaultText(), "0.99");
    EXPECT_EQ(renderSetting("samples_per_voxel").defaultText(), "1");
    EXPECT_EQ(renderSetting("smooth_boundaries").defaultText(), "smooth");
    EXPECT_EQ(renderSetting("jitter").defaultText(), "on");
    EXPECT_EQ(renderSetting("background").defaultText(), "0.12,0.13,0.16");
    EXPECT_EQ(renderSetting("cool_color").defaultText(), "0,0,0.35");
    EXPECT_EQ(renderSetting("gradient_full_scale_hu_per_mm").defaultText(), "300");
    EXPECT_EQ(renderSetting("weights.global").defaultText(), "1");
    EXPECT_EQ(renderSetting("weights.background").defaultText(), "0");
    EXPECT_EQ(renderSetting("silhouette.s1").defaultText(), "0.4");
    EXPECT_EQ(renderSetting("silhouette.p").defaultText(), "0.5");
    EXPECT_EQ(renderSetting("interaction_samples").defaultText(), "0.5");
}

// Each setting alone changed to another valid value survives a render-settings file, and changes
// nothing else: the writer and the reader use the same key for it.
TEST(RenderSettingsSchema, EverySettingRoundTripsThroughTheSettingsFileAlone)
{
    for (const SettingField* f : allFields()) {
        RenderSettings changed;
        Diagnostics diagnostics;
        setOtherValue(*f, changed);
        ASSERT_NE(f->valueText(changed), f->defaultText()) << f->key;
        const RenderSettings back =
            readRenderSettingsJson(writeRenderSettingsJson(changed), "settings.json", diagnostics);
        EXPECT_EQ(allValues(back), allValues(changed)) << f->key;
    }
}

// The session keys are the file format: renaming one would orphan saved sessions.
TEST(RenderSettingsSchema, SessionKeysAreTheFileFormat)
{
    RenderSettings s;
    s.ertThreshold = 0.5;
    s.weights.segment = 2.0;
    s.silhouetteP = 1.5;
    s.smoothBoundaries = false;
    s.composition = CompositionMode::ImportanceAware;
    const nlohmann::json j = nlohmann::json::parse(writeRenderSettingsJson(s));
    EXPECT_EQ(j.at("ert_threshold"), 0.5);
    EXPECT_EQ(j.at("weights").at("segment"), 2.0);
    EXPECT_EQ(j.at("silhouette").at(2), 1.5);
    EXPECT_EQ(j.at("smooth_boundaries"), false);
    EXPECT_EQ(j.at("composition"), "importance");
    Diagnostics diagnostics;
    const RenderSettings alias =
        readRenderSettingsJson(R"({"composition": "front-to-back", "jitter": false})", "settings.json", diagnostics);
    EXPECT_EQ(alias.composition, CompositionMode::FrontToBack);
    EXPECT_FALSE(alias.jitter);
}

TEST(RenderSettingsSchema, CommandLineValuesAreCheckedAndAppliedWhole)
{
    RenderSettings s;
    const std::string before = allValues(s);
    const SettingField& ert = renderSetting("ert_threshold");
    for (const char* bad : {"0", "1.5", "nan", "inf", "-inf", "", "0.5x", "0,5", "1e999"}) {
        const auto error = applySettingText(ert, "--ert", bad, s);
        ASSERT_TRUE(error) << bad;
        EXPECT_EQ(error->rfind("--ert ", 0), 0u) << *error;
        EXPECT_EQ(allValues(s), before) << bad;
    }
    EXPECT_EQ(*applySettingText(ert, "--ert", "0", s), "--ert must be in 0.001..1, got '0'");
    EXPECT_EQ(*applySettingText(ert, "--ert", "x", s), "--ert needs a number, got 'x'");
    EXPECT_FALSE(applySettingText(ert, "--ert", "0.001", s)); // both ends of the range are valid
    EXPECT_EQ(s.ertThreshold, 0.001);
    EXPECT_FALSE(applySettingText(ert, "--ert", "1", s));
    EXPECT_EQ(s.ertThreshold, 1.0);

    const SettingField& shading = renderSetting("shading");
    EXPECT_EQ(*applySettingText(shading, "--shading", "phong", s),
              "--shading must be none, blinn-phong or tone, got 'phong'");
    EXPECT_FALSE(applySettingText(shading, "--shading", "tone", s));
    EXPECT_EQ(s.shading, ShadingMode::Tone);
    EXPECT_TRUE(applySettingText(renderSetting("smooth_boundaries"), "--boundaries", "round", s));
    EXPECT_FALSE(applySettingText(renderSetting("smooth_boundaries"), "--boundaries", "voxel", s));
    EXPECT_FALSE(s.smoothBoundaries);

    const SettingField& background = renderSetting("background");
    const RenderSettings beforeColour = s;
    EXPECT_EQ(*applySettingText(background, "--background", "0.1,0.2", s),
              "--background needs 3 comma-separated numbers, got '0.1,0.2'");
    EXPECT_EQ(*applySettingText(background, "--background", "0.1,2,0.3", s), "--background G must be in 0..1, got '2'");
    EXPECT_EQ(allValues(s), allValues(beforeColour));
    EXPECT_FALSE(applySettingText(background, "--background", "0,0.5,1", s));
    EXPECT_EQ(s.background, glm::vec3(0.0f, 0.5f, 1.0f));
}

TEST(RenderSettingsSchema, GroupValuesAreAllOrNothing)
{
    const SettingGroup* weights = nullptr;
    for (const SettingGroup& g : renderSettingGroups())
        if (g.key == "weights")
            weights = &g;
    ASSERT_TRUE(weights);
    RenderSettings s;
    const std::string before = allValues(s);
    EXPECT_EQ(*applyGroupText(*weights, "1,2,3,4,-5,6", s), "--weights SEG must be in 0..10000, got '-5'");
    EXPECT_EQ(*applyGroupText(*weights, "1,2,3", s), "--weights needs 6 comma-separated numbers, got '1,2,3'");
    EXPECT_EQ(*applyGroupText(*weights, "1,2,3,4,5,", s), "--weights BG needs a number, got ''");
    EXPECT_EQ(allValues(s), before); // a bad member changes no other member either
    EXPECT_FALSE(applyGroupText(*weights, "0,1e4,2,3,4,5", s));
    EXPECT_EQ(s.weights.global, 0.0);
    EXPECT_EQ(s.weights.intensity, 1e4);
    EXPECT_EQ(s.weights.background, 5.0);
}

TEST(RenderSettingsSchema, UsageNamesEveryOptionWithItsRangeAndDefault)
{
    const std::string usage = renderSettingsUsage(100000); // one line per option
    for (const SettingField& f : renderSettingFields()) {
        EXPECT_NE(usage.find("  --" + std::string(f.option) + " " + std::string(f.metavar)), std::string::npos)
            << f.option;
        EXPECT_NE(usage.find("default " + f.defaultText() + ")"), std::string::npos) << f.option;
    }
    for (const SettingGroup& g : renderSettingGroups())
        EXPECT_NE(usage.find("  --" + std::string(g.option) + " "), std::string::npos) << g.option;
    EXPECT_NE(usage.find("(0.001..1; default 0.99)"), std::string::npos);
    EXPECT_NE(usage.find("(none, blinn-phong or tone; default blinn-phong)"), std::string::npos);
    std::istringstream lines(renderSettingsUsage(100));
    std::string line;
    while (std::getline(lines, line))
        // An option's head may be longer; wrapped text never is.
        if (line.find("  --") != 0) {
            EXPECT_LE(line.size(), 100u) << line;
        }
}
