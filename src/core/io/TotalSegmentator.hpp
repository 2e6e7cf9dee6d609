#pragma once
// Import of TotalSegmentator output (feature D2): class names become a description grouped by
// body system with readable captions and distinct colours. The class-to-system table is the data
// file anatomy/totalsegmentator_classes.tsv (embedded at build time), covering the 104-class v1
// and the 117-class v2 "total" schemes. Descriptions and the Swedish and German captions and
// synonyms come from anatomy/totalsegmentator_text.tsv (core/io/TotalSegmentatorText.hpp), group
// names in Latin too.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/Anatomy.hpp"

namespace ves {

struct SegmentClass {
    std::int64_t id = 0;
    std::string name; // TotalSegmentator class name, e.g. "kidney_left"
};

// Reads a class list: one class per line, "id<TAB or spaces>name[<TAB>anything]"; blank lines and
// lines starting with '#' are skipped, a header line whose first field is not an integer is
// skipped. Throws LoadError with the line number for malformed lines and duplicate ids.
std::vector<SegmentClass> parseClassList(std::string_view text, const std::string& sourceName);
std::vector<SegmentClass> readClassListFile(const std::filesystem::path& path);

// Parses the label table that TotalSegmentator v2 embeds as XML in a NIfTI header extension
// (a <CaretExtension>-style <LabelTable> with <Label Key="1" Red=".." ...>spleen</Label>).
// Throws LoadError when the text holds no label table.
std::vector<SegmentClass> parseTotalSegmentatorExtension(std::string_view xml, const std::string& sourceName);

// Readable caption for a class name: "kidney_left" -> "Kidney (left)", "vertebrae_L3" ->
// "Vertebra L3", "rib_left_7" -> "Rib 7 (left)". Uses the table's caption when it has one.
std::string captionForClass(const std::string& className);

// Builds the grouped description: body systems (digestive, urinary, circulatory, respiratory,
// skeletal with sub-groups vertebral column / ribs / pelvis / ..., muscular, endocrine, nervous,
// ...), captions, synonyms where known, and distinct colours. Unknown class names go to a group
// "Other structures" with a generated caption.
Anatomy buildTotalSegmentatorAnatomy(const std::vector<SegmentClass>& classes);

// True when the class name is in the embedded table.
bool isKnownTotalSegmentatorClass(const std::string& className);

struct TotalSegmentatorTexts;
// Throws LoadError (naming the text table's line) when a key of `texts` is neither a class name of
// the embedded class table, spelled exactly so, nor one of its groups ("Body", the systems, their
// subgroups, "Other structures"). The embedded texts are checked so when the table is first used.
void checkTotalSegmentatorTextKeys(const TotalSegmentatorTexts& texts);

} // namespace ves
