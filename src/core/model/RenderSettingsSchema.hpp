#pragma once
// The one description of every render setting (RenderSettings in Scene.hpp): its name in session
// files and on the command line, type, range, unit, label and help text. The default is the value
// of a default-constructed RenderSettings, so it lives in one place too. The session reader and
// writer, the Rendering settings panel and vesalius-render's options and --help are all generated
// from this table: to add a setting, add a member to RenderSettings and a row to the table in
// RenderSettingsSchema.cpp (docs/ARCHITECTURE.md, "Where to change what").
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "core/SettingRanges.hpp"
#include "core/model/Scene.hpp"

// Marks a literal for Qt's lupdate without making core depend on Qt; the panel translates the
// texts with QCoreApplication::translate(kSettingsTranslationContext, text).
#ifndef QT_TRANSLATE_NOOP
#define QT_TRANSLATE_NOOP(context, text) text
#endif

namespace ves {

inline constexpr const char* kSettingsTranslationContext = "ves::RenderSettings";

enum class SettingKind {
    Number, // a double within `range`
    Toggle, // a bool: JSON true/false, two words on the command line (choices[0] is "on")
    Choice, // an enum: one word per value
    Color,  // linear RGB, each component within `range`
};

struct SettingChoice {
    std::string_view word;       // in session files and on the command line ("blinn-phong")
    std::string_view label;      // in the panel ("Blinn-Phong"), translatable
    int value = 0;               // the enum's value (Choice) or 1 / 0 (Toggle)
    std::string_view alias = {}; // another accepted word ("front-to-back" for "dvr"), may be empty
};

// Every string_view here views a literal, so .data() is null-terminated (for Qt's translate).
struct SettingField {
    std::string_view key;     // session JSON key, within its group's object if it has one
    std::string_view option;  // command-line option without "--"; empty for members of a group
    std::string_view metavar; // placeholder in --help and messages: "X", "MODE", "S1" (group member)
    SettingKind kind = SettingKind::Number;
    NumericRange range;                     // Number: the value; Color: each component; unused otherwise
    std::string_view label;                 // panel label with its keyboard mnemonic, translatable
    std::string_view help;                  // what it does for the image, for tooltips and --help, translatable
    std::span<const SettingChoice> choices; // Toggle and Choice
    // Number: the value; Toggle: 1 or 0; Choice: the enum's value. Color uses getColor/setColor.
    double (*get)(const RenderSettings&) = nullptr;
    void (*set)(RenderSettings&, double) = nullptr;
    glm::vec3 (*getColor)(const RenderSettings&) = nullptr;
    void (*setColor)(RenderSettings&, glm::vec3) = nullptr;

    // The value as written in sessions and on the command line: "0.3", "blinn-phong", "0.3,0.15,0".
    std::string valueText(const RenderSettings& settings) const;
    std::string defaultText() const { return valueText(RenderSettings{}); }
    const SettingChoice* choiceByWord(std::string_view word) const; // alias accepted; nullptr if none
    const SettingChoice* choiceByValue(int value) const;
    std::string choiceWords() const; // "none, blinn-phong or tone"
};

// Settings set together: one command-line option taking the members comma-separated, and one
// session key holding them as an object by member key (weights) or as an array (silhouette).
struct SettingGroup {
    std::string_view key;
    bool sessionArray = false;
    std::string_view option;
    std::string_view help; // translatable
    std::span<const SettingField> members;
};

// In panel and --help order.
std::span<const SettingField> renderSettingFields();
std::span<const SettingGroup> renderSettingGroups();

// By session key: "ambient", or "weights.global" / "silhouette.p" for group members. Throws
// std::out_of_range for a key the schema does not have (a programming error, caught by tests).
const SettingField& renderSetting(std::string_view path);

// Parses `text` (a command-line value) for `field` and stores it in `settings`; on a bad value
// returns the message ("--ert must be in 0.001..1, got '0'") and leaves `settings` unchanged.
// `name` names the value in messages ("--ert", "--weights SEG").
std::optional<std::string> applySettingText(const SettingField& field, std::string_view name, std::string_view text,
                                            RenderSettings& settings);
// The same for a group's comma-separated members ("--silhouette 0.4,3,0.5").
std::optional<std::string> applyGroupText(const SettingGroup& group, std::string_view text, RenderSettings& settings);

// The command-line options of every setting, one entry per option, wrapped to `width` columns:
// "  --ert X   <help> (0.001..1; default 0.99)".
std::string renderSettingsUsage(int width = 100);

} // namespace ves
