#pragma once
// Texts of the TotalSegmentator classes and groups (issue 17): descriptions and the captions and
// synonyms in languages other than English and Latin, from the data file
// anatomy/totalsegmentator_text.tsv (embedded at build time). One row per key and language:
//   key<TAB>language<TAB>caption<TAB>synonyms<TAB>description
// key is a class name of anatomy/totalsegmentator_classes.tsv or "group:<English group name>";
// language is "en" (stored under "", the default) or a lower-case code such as la, sv or de;
// synonyms are separated by ';'. English captions of classes live in the class table, so an en
// row of a class holds only a description. The format is documented in docs/ANATOMY_FORMAT.md.
#include <map>
#include <string>
#include <string_view>

#include "core/model/Anatomy.hpp"

namespace ves {

// The texts of one class or group, merged over its rows. Keys of the maps are language codes,
// "" for English.
struct StructureText {
    LocalizedText caption; // never "" for a class (the class table has the English caption)
    LocalizedList synonyms;
    LocalizedText description;
    int firstLine = 0; // line of the key's first row, for messages
};

struct TotalSegmentatorTexts {
    std::map<std::string, StructureText, std::less<>> classes; // by class name as in the class table
    std::map<std::string, StructureText, std::less<>> groups;  // by English group name
};

inline constexpr std::string_view kGroupKeyPrefix = "group:";

// Parses the text table (trailing empty columns may be left out). Throws LoadError ("FILE:LINE:
// problem; what to do") for rows with fewer than 2 or more than 5 columns, an empty key, a language that is not 2-3
// lower-case letters, a key and language given twice, and an English caption for a class.
TotalSegmentatorTexts parseTotalSegmentatorTexts(std::string_view text, const std::string& sourceName);

// The embedded table, parsed once. Throws LoadError when the build did not embed it or it is malformed.
const TotalSegmentatorTexts& totalSegmentatorTexts();

// Merges `text` into a label: captions and synonyms per language (added, never replacing the
// class table's English and Latin), and the descriptions as the label's info per language.
void applyStructureText(const StructureText& text, AnatomyLabel& label);
// The same for a group: names per language (not the English one) and the descriptions as info.
void applyStructureText(const StructureText& text, AnatomyGroup& group);

} // namespace ves
