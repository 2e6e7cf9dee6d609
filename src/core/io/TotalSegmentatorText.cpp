#include "core/io/TotalSegmentatorText.hpp"

#include <algorithm>
#include <vector>

#include "core/Error.hpp"
#include "core/Resources.hpp"
#include "core/util/Strings.hpp"

namespace ves {

namespace {

constexpr std::string_view kTextResource = "totalsegmentator_text.tsv";
const std::string kTextSource = "anatomy/totalsegmentator_text.tsv";
constexpr std::size_t kColumns = 5; // key, language, caption, synonyms, description

// A language code: 2 or 3 lower-case ASCII letters ("en", "la", "sv", "de", "fil").
bool isLanguageCode(std::string_view s)
{
    return s.size() >= 2 && s.size() <= 3 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

std::vector<std::string> splitSynonyms(std::string_view s)
{
    std::vector<std::string> parts;
    for (const std::string_view part : splitOn(s, ';'))
        if (const std::string_view t = trimView(part); !t.empty())
            parts.emplace_back(t);
    return parts;
}

void addMissing(std::vector<std::string>& list, const std::vector<std::string>& more)
{
    for (const std::string& s : more)
        if (std::find(list.begin(), list.end(), s) == list.end())
            list.push_back(s);
}

} // namespace

TotalSegmentatorTexts parseTotalSegmentatorTexts(std::string_view text, const std::string& sourceName)
{
    TotalSegmentatorTexts texts;
    std::map<std::pair<std::string, std::string>, std::size_t> seen; // (key, language) -> line
    const std::vector<std::string_view> lines = splitLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string_view line = lines[i];
        if (trimView(line).empty() || trimView(line).front() == '#')
            continue;
        const std::size_t lineNumber = i + 1;
        const std::string where = sourceName + ":" + std::to_string(lineNumber) + ": ";
        std::vector<std::string_view> f = splitOn(line, '\t');
        for (std::string_view& field : f)
            field = trimView(field);
        // Trailing empty columns may be missing (editors strip trailing tabs).
        if (f.size() < 2 || f.size() > kColumns)
            throw LoadError(where +
                            "expected up to 5 tab-separated columns (key, language, caption, synonyms, "
                            "description), found " +
                            std::to_string(f.size()) + "; fix the table and rebuild");
        f.resize(kColumns);
        const std::string key(f[0]);
        const std::string language(f[1]);
        if (key.empty() || key == kGroupKeyPrefix)
            throw LoadError(where + "the key is empty; give a class name or 'group:<English group name>'");
        if (!isLanguageCode(language))
            throw LoadError(where + "language '" + language + "' of '" + key +
                            "' is not a code of 2-3 lower-case letters (en, la, sv, de, ...); fix the table and "
                            "rebuild");
        if (const auto [it, inserted] = seen.emplace(std::pair(key, language), lineNumber); !inserted)
            throw LoadError(where + "'" + key + "' has a second row for language '" + language +
                            "' (the first is line " + std::to_string(it->second) + "); merge the two rows and rebuild");
        const bool isGroup = key.rfind(kGroupKeyPrefix, 0) == 0;
        const std::string lang = language == "en" ? std::string() : language;
        if (!isGroup && lang.empty() && !f[2].empty())
            throw LoadError(where + "class '" + key +
                            "' has an English caption here; English captions belong in "
                            "anatomy/totalsegmentator_classes.tsv, so leave this column empty");
        if (isGroup && lang.empty() && !f[2].empty())
            throw LoadError(where + "group '" + key +
                            "' has an English caption here; the key names the group in English, so leave this "
                            "column empty");
        StructureText& entry = isGroup ? texts.groups[key.substr(kGroupKeyPrefix.size())] : texts.classes[key];
        if (entry.firstLine == 0)
            entry.firstLine = static_cast<int>(lineNumber);
        if (!f[2].empty())
            entry.caption[lang] = std::string(f[2]);
        if (!f[3].empty())
            entry.synonyms[lang] = splitSynonyms(f[3]);
        if (!f[4].empty())
            entry.description[lang] = std::string(f[4]);
    }
    return texts;
}

const TotalSegmentatorTexts& totalSegmentatorTexts()
{
    static const TotalSegmentatorTexts texts = [] {
        const std::string_view text = anatomyResource(kTextResource);
        if (text.empty())
            throw LoadError(kTextSource + " is not embedded in this build, so TotalSegmentator structures would have "
                                          "no descriptions; rebuild (src/core/CMakeLists.txt embeds it via "
                                          "ves_embed_files)");
        return parseTotalSegmentatorTexts(text, kTextSource);
    }();
    return texts;
}

void applyStructureText(const StructureText& text, AnatomyLabel& label)
{
    for (const auto& [lang, caption] : text.caption)
        label.caption.try_emplace(lang, caption);
    for (const auto& [lang, names] : text.synonyms)
        addMissing(label.synonyms[lang], names);
    for (const auto& [lang, description] : text.description)
        label.info[lang] = description;
}

void applyStructureText(const StructureText& text, AnatomyGroup& group)
{
    for (const auto& [lang, name] : text.caption)
        group.name.try_emplace(lang, name);
    for (const auto& [lang, description] : text.description)
        group.info[lang] = description;
}

} // namespace ves
