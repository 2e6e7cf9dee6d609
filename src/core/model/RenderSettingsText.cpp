// The render settings as command-line text (core/model/RenderSettingsSchema.hpp): option values
// parsed and checked against their ranges, and the --help section written from the schema.
#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/RenderSettingsSchema.hpp"
#include "core/util/Strings.hpp"

namespace ves {

namespace {

std::string quoted(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

// `text` as numbers separated by commas, each within `range`; `names` name them in messages.
std::optional<std::string> parseNumbers(std::string_view name, std::string_view text,
                                        const std::vector<std::string_view>& names,
                                        const std::vector<NumericRange>& numberRanges, std::vector<double>& out)
{
    const std::vector<std::string_view> parts = splitOn(text, ',');
    if (parts.size() != numberRanges.size())
        return std::string(name) + " needs " + std::to_string(numberRanges.size()) + " comma-separated numbers, got " +
               quoted(text);
    out.clear();
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const std::string what = std::string(name) + (names[i].empty() ? "" : " " + std::string(names[i]));
        const std::optional<double> v = parseNumber(parts[i]);
        if (!v)
            return what + " needs a number, got " + quoted(parts[i]);
        if (!numberRanges[i].contains(*v))
            return what + " must be in " + numberRanges[i].text() + ", got " + quoted(parts[i]);
        out.push_back(*v);
    }
    return std::nullopt;
}

} // namespace

std::optional<std::string> applySettingText(const SettingField& field, std::string_view name, std::string_view text,
                                            RenderSettings& settings)
{
    switch (field.kind) {
    case SettingKind::Number: {
        const std::optional<double> v = parseNumber(text);
        if (!v)
            return std::string(name) + " needs a number, got " + quoted(text);
        if (!field.range.contains(*v))
            return std::string(name) + " must be in " + field.range.text() + ", got " + quoted(text);
        field.set(settings, *v);
        return std::nullopt;
    }
    case SettingKind::Toggle:
    case SettingKind::Choice: {
        const SettingChoice* c = field.choiceByWord(text);
        if (!c)
            return std::string(name) + " must be " + field.choiceWords() + ", got " + quoted(text);
        field.set(settings, c->value);
        return std::nullopt;
    }
    case SettingKind::Color: {
        std::vector<double> v;
        if (auto error = parseNumbers(name, text, {"R", "G", "B"}, {field.range, field.range, field.range}, v))
            return error;
        field.setColor(settings, glm::vec3(glm::dvec3(v[0], v[1], v[2])));
        return std::nullopt;
    }
    }
    return std::string(name) + ": unknown setting kind";
}

std::optional<std::string> applyGroupText(const SettingGroup& group, std::string_view text, RenderSettings& settings)
{
    std::vector<std::string_view> names;
    std::vector<NumericRange> memberRanges;
    for (const SettingField& f : group.members) {
        names.push_back(f.metavar);
        memberRanges.push_back(f.range);
    }
    std::vector<double> values;
    if (auto error = parseNumbers("--" + std::string(group.option), text, names, memberRanges, values))
        return error;
    for (std::size_t i = 0; i < values.size(); ++i)
        group.members[i].set(settings, values[i]);
    return std::nullopt;
}

namespace {

// "  --name METAVAR" padded to `column`, then `text` wrapped to `width` with a hanging indent.
void appendEntry(std::string& out, const std::string& head, const std::string& text, std::size_t column,
                 std::size_t width)
{
    std::string line = head;
    if (line.size() + 1 >= column) {
        out += line + "\n";
        line.clear();
    }
    line.resize(column, ' ');
    std::size_t lineLength = column;
    std::istringstream words(text);
    std::string word;
    bool first = true;
    while (words >> word) {
        if (!first && lineLength + 1 + word.size() > width) {
            out += line + "\n";
            line = std::string(column, ' ');
            lineLength = column;
            first = true;
        }
        if (!first) {
            line += ' ';
            ++lineLength;
        }
        line += word;
        lineLength += word.size();
        first = false;
    }
    out += line + "\n";
}

} // namespace

std::string renderSettingsUsage(int width)
{
    constexpr std::size_t kColumn = 28;
    const std::size_t columns = static_cast<std::size_t>(std::max(width, 40));
    const RenderSettings defaults;
    std::string out;
    for (const SettingField& f : renderSettingFields()) {
        std::string about(f.help);
        switch (f.kind) {
        case SettingKind::Number:
            about += " (" + f.range.text() + "; default " + f.valueText(defaults) + ")";
            break;
        case SettingKind::Toggle:
        case SettingKind::Choice:
            about += " (" + f.choiceWords() + "; default " + f.valueText(defaults) + ")";
            break;
        case SettingKind::Color:
            about += " (each " + f.range.text() + "; default " + f.valueText(defaults) + ")";
            break;
        }
        appendEntry(out, "  --" + std::string(f.option) + " " + std::string(f.metavar), about, kColumn, columns);
    }
    for (const SettingGroup& g : renderSettingGroups()) {
        std::string metavar, about(g.help), defaultsText;
        for (const SettingField& f : g.members) {
            metavar += (metavar.empty() ? "" : ",") + std::string(f.metavar);
            defaultsText += (defaultsText.empty() ? "" : ",") + f.valueText(defaults);
            std::string label(f.label);
            std::erase(label, '&');
            about += " " + std::string(f.metavar) + ": " + label + " (" + f.range.text() + ").";
        }
        about += " (default " + defaultsText + ")";
        appendEntry(out, "  --" + std::string(g.option) + " " + metavar, about, kColumn, columns);
    }
    return out;
}

} // namespace ves
