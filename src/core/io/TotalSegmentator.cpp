#include "core/io/TotalSegmentator.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <utility>

#include <pugixml.hpp>

#include "core/Error.hpp"
#include "core/Resources.hpp"
#include "core/io/TotalSegmentatorText.hpp"
#include "core/util/Strings.hpp"

namespace ves {

namespace {

constexpr std::string_view kTableResource = "totalsegmentator_classes.tsv";
const std::string kTableSource = "anatomy/totalsegmentator_classes.tsv";
// Table rows with this system go to the same group as unknown class names.
const std::string kOtherSystem = "Other";
const std::string kOtherGroup = "Other structures";
const std::string kRootGroup = "Body";

// Display order of the body systems; systems the table names beyond these follow in table order,
// "Other structures" is always last.
const std::array<std::string_view, 9> kSystemOrder = {
    "Digestive system", "Urinary system",  "Reproductive system", "Circulatory system", "Respiratory system",
    "Skeletal system",  "Muscular system", "Endocrine system",    "Nervous system",
};

enum class IntParse { Ok, NotInteger, OutOfRange };

IntParse parseInt64(std::string_view s, std::int64_t& value)
{
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return IntParse::NotInteger;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range)
        return IntParse::OutOfRange;
    if (ec != std::errc() || ptr != s.data() + s.size())
        return IntParse::NotInteger;
    return IntParse::Ok;
}

bool parseHexColor(std::string_view s, glm::vec3& color)
{
    if (s.size() != 7 || s[0] != '#')
        return false;
    unsigned value = 0;
    const auto [ptr, ec] = std::from_chars(s.data() + 1, s.data() + 7, value, 16);
    if (ec != std::errc() || ptr != s.data() + 7)
        return false;
    color = glm::vec3((value >> 16) & 0xffu, (value >> 8) & 0xffu, value & 0xffu) / 255.0f;
    return true;
}

// A class name without surrounding blanks and without a mask file's ".nii.gz"/".nii" suffix, so that
// names taken from a folder of one-structure masks match the table.
std::string_view bareClassName(std::string_view name)
{
    name = trimView(name);
    for (const std::string_view ext : {std::string_view(".nii.gz"), std::string_view(".nii")})
        if (name.size() > ext.size() && endsWithNoCase(name, ext)) {
            name.remove_suffix(ext.size());
            break;
        }
    return name;
}

// Lookup key: bare name in ASCII lower case ("Vertebrae_L3" and "vertebrae_l3" name the same class).
std::string classKey(std::string_view name)
{
    return toLowerAscii(bareClassName(name));
}

// Words of a snake_case (or kebab-case, dotted, spaced) class name; empty words are dropped.
std::vector<std::string_view> nameWords(std::string_view name)
{
    std::vector<std::string_view> words;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= name.size(); ++i) {
        const bool separator =
            i == name.size() || name[i] == '_' || name[i] == '-' || name[i] == '.' || isAsciiSpace(name[i]);
        if (!separator)
            continue;
        if (i > start)
            words.push_back(name.substr(start, i - start));
        start = i + 1;
    }
    return words;
}

// "left" or "right" when exactly one word of the name says so, otherwise empty. `sideWord` receives
// the index of that word.
std::string sideOf(const std::vector<std::string_view>& words, std::size_t* sideWord = nullptr)
{
    std::string side;
    int count = 0;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string w = toLowerAscii(words[i]);
        if (w == "left" || w == "right") {
            side = w;
            ++count;
            if (sideWord)
                *sideWord = i;
        }
    }
    return count == 1 ? side : std::string();
}

std::string sideOfClass(std::string_view className)
{
    return sideOf(nameWords(bareClassName(className)));
}

// Caption made from the words of a name the table does not know.
std::string generatedCaption(std::string_view className)
{
    const std::string_view name = bareClassName(className);
    std::vector<std::string_view> words = nameWords(name);
    std::size_t sideWord = 0;
    const std::string side = sideOf(words, &sideWord);
    if (!side.empty())
        words.erase(words.begin() + static_cast<std::ptrdiff_t>(sideWord));

    // A name in capitals throughout ("LIVER") is shouted, not an acronym: lower-case all of it.
    const bool allCaps = std::none_of(name.begin(), name.end(), [](char c) { return c >= 'a' && c <= 'z'; });
    bool allNumbers = !words.empty();
    std::string caption;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string_view w = words[i];
        const bool hasDigit = std::any_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
        const bool hasLower = std::any_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; });
        const bool hasUpper = std::any_of(w.begin(), w.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
        allNumbers = allNumbers && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
        std::string word;
        if (hasUpper && !hasLower && (hasDigit || !allCaps))
            word = std::string(w); // level or acronym: "L3", "T12", "IVC"
        else
            word = toLowerAscii(w);
        if (i == 0 && word == "vertebrae")
            word = "vertebra"; // TotalSegmentator names each vertebra "vertebrae_<level>"
        if (!caption.empty())
            caption += ' ';
        caption += word;
    }
    if (caption.empty())
        caption = side.empty() ? "Unnamed structure" : "Structure";
    else if (allNumbers)
        caption = "Structure " + caption;
    caption[0] = upperAscii(caption[0]);
    if (!side.empty())
        caption += " (" + side + ")";
    return caption;
}

// ---- The embedded class table ----

struct TableEntry {
    std::string name;                   // class name as in the table
    std::string system;                 // body system, or kOtherSystem
    std::vector<std::string> subgroups; // nested group path below the system, may be empty
    std::string caption;                // English caption
    std::string latin;                  // Latin caption, may be empty
    glm::vec3 color{1.0f};
    std::vector<std::string> synonyms;
    std::size_t order = 0; // row index: display order within a group
};

struct ClassTable {
    std::vector<TableEntry> entries;
    std::unordered_map<std::string, std::size_t> byKey; // classKey(name) -> index into entries
    std::vector<std::string> systems;                   // distinct systems in table order

    const TableEntry* find(std::string_view name) const
    {
        const auto it = byKey.find(classKey(name));
        return it == byKey.end() ? nullptr : &entries[it->second];
    }
};

std::vector<std::string> splitTrimmed(std::string_view s, char sep)
{
    std::vector<std::string> parts;
    for (const std::string_view part : splitOn(s, sep))
        if (const std::string_view t = trimView(part); !t.empty())
            parts.emplace_back(t);
    return parts;
}

// Parses the table format described in the file's header. Errors here mean the shipped data file
// is broken, so the messages point at the file in the source tree.
ClassTable parseClassTable(std::string_view text, const std::string& sourceName)
{
    ClassTable table;
    const std::vector<std::string_view> lines = splitLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string_view line = lines[i];
        if (trimView(line).empty() || trimView(line).front() == '#')
            continue;
        const std::string where = sourceName + ":" + std::to_string(i + 1) + ": ";
        std::vector<std::string_view> f = splitOn(line, '\t');
        for (std::string_view& field : f)
            field = trimView(field);
        if (f.size() < 6)
            throw LoadError(where +
                            "expected at least 6 tab-separated columns (class_name, system, subgroup, "
                            "caption, latin, colour), found " +
                            std::to_string(f.size()) + "; fix the table and rebuild");
        TableEntry e;
        e.name = std::string(f[0]);
        e.system = std::string(f[1]);
        e.subgroups = splitTrimmed(f[2], '/');
        e.caption = std::string(f[3]);
        e.latin = std::string(f[4]);
        if (f.size() > 6)
            e.synonyms = splitTrimmed(f[6], ';');
        e.order = table.entries.size();
        if (e.name.empty() || e.system.empty() || e.caption.empty())
            throw LoadError(where + "class_name, system and caption must not be empty; fix the table and rebuild");
        if (!parseHexColor(f[5], e.color))
            throw LoadError(where + "colour '" + std::string(f[5]) + "' of '" + e.name +
                            "' is not #rrggbb; fix the table and rebuild");
        if (!table.byKey.emplace(classKey(e.name), e.order).second)
            throw LoadError(where + "class '" + e.name + "' is listed twice; list each class once and rebuild");
        if (std::find(table.systems.begin(), table.systems.end(), e.system) == table.systems.end())
            table.systems.push_back(e.system);
        table.entries.push_back(std::move(e));
    }
    if (table.entries.empty())
        throw LoadError(sourceName + ": the TotalSegmentator class table has no rows; rebuild with the data file "
                                     "from the source tree");
    return table;
}

// Every key of the text table names a class or a group of the class table (a typo there would
// silently lose a description). Throws LoadError naming the line of the text table.
void checkTextKeys(const ClassTable& table, const TotalSegmentatorTexts& texts)
{
    const std::string textSource = "anatomy/totalsegmentator_text.tsv";
    for (const auto& [name, text] : texts.classes)
        if (const TableEntry* e = table.find(name); !e || e->name != name)
            throw LoadError(textSource + ":" + std::to_string(text.firstLine) + ": '" + name +
                            "' is not a class name of " + kTableSource +
                            "; use the class name exactly as the class table spells it, or "
                            "'group:<name>' for a group, and rebuild");
    std::vector<std::string> groups = {kRootGroup, kOtherGroup};
    for (const TableEntry& e : table.entries) {
        groups.push_back(e.system);
        groups.insert(groups.end(), e.subgroups.begin(), e.subgroups.end());
    }
    for (const auto& [name, text] : texts.groups)
        if (std::find(groups.begin(), groups.end(), name) == groups.end())
            throw LoadError(textSource + ":" + std::to_string(text.firstLine) + ": group '" + name +
                            "' is not a system or subgroup of " + kTableSource + " (nor '" + kRootGroup + "' or '" +
                            kOtherGroup + "'); fix the key and rebuild");
}

// The table, parsed once. Throws LoadError when the build did not embed it or it is malformed (both
// build defects); a throwing initialisation is retried on the next call.
const ClassTable& classTable()
{
    static const ClassTable table = [] {
        const std::string_view text = anatomyResource(kTableResource);
        if (text.empty())
            throw LoadError(kTableSource + " is not embedded in this build, so TotalSegmentator class names cannot be "
                                           "grouped; rebuild (src/core/CMakeLists.txt embeds it via ves_embed_files)");
        ClassTable parsed = parseClassTable(text, kTableSource);
        checkTextKeys(parsed, totalSegmentatorTexts());
        return parsed;
    }();
    return table;
}

// ---- Building the description ----

// A group named `name` in English, with its Latin, Swedish, German... names and descriptions from
// the text table.
AnatomyGroup makeGroup(const std::string& name)
{
    AnatomyGroup group;
    group.name[""] = name;
    const auto& groups = totalSegmentatorTexts().groups;
    if (const auto it = groups.find(name); it != groups.end())
        applyStructureText(it->second, group);
    return group;
}

// The child group named `name`, created (at the end) when missing.
AnatomyGroup& childGroup(AnatomyGroup& parent, const std::string& name)
{
    for (AnatomyGroup& g : parent.groups)
        if (g.defaultName() == name)
            return g;
    parent.groups.push_back(makeGroup(name));
    return parent.groups.back();
}

std::string sideInfo(const std::string& side)
{
    return side.empty() ? std::string() : ", " + side + " side";
}

void addSynonym(AnatomyLabel& label, const std::string& synonym)
{
    if (synonym.empty() || synonym == label.defaultCaption())
        return;
    std::vector<std::string>& english = label.synonyms[""];
    if (std::find(english.begin(), english.end(), synonym) == english.end())
        english.push_back(synonym);
}

AnatomyLabel knownLabel(const SegmentClass& cls, const TableEntry& e)
{
    AnatomyLabel label;
    label.id = cls.id;
    label.caption[""] = e.caption;
    if (!e.latin.empty())
        label.caption["la"] = e.latin;
    label.color = e.color;
    addSynonym(label, std::string(bareClassName(cls.name)));
    for (const std::string& s : e.synonyms)
        addSynonym(label, s);
    // The description and the other languages; without a description (a table row added without
    // one) the info says at least where the structure belongs.
    const auto& texts = totalSegmentatorTexts().classes;
    if (const auto it = texts.find(e.name); it != texts.end())
        applyStructureText(it->second, label);
    if (!label.info.count("")) {
        const std::string system = e.system == kOtherSystem ? kOtherGroup : e.system;
        label.info[""] = system + sideInfo(sideOfClass(cls.name)) + ".";
    }
    return label;
}

AnatomyLabel unknownLabel(const SegmentClass& cls, std::size_t n)
{
    AnatomyLabel label;
    label.id = cls.id;
    const std::string bare(bareClassName(cls.name));
    if (bare.empty()) {
        label.caption[""] = "Structure " + std::to_string(cls.id);
        label.info[""] = "Label " + std::to_string(cls.id) + " has no class name.";
    } else {
        label.caption[""] = generatedCaption(bare);
        label.info[""] = "Class '" + bare + "' is not in the TotalSegmentator class table; caption made from its name" +
                         sideInfo(sideOfClass(bare)) + ".";
        addSynonym(label, bare);
    }
    label.color = distinctColor(n);
    return label;
}

} // namespace

std::vector<SegmentClass> parseClassList(std::string_view text, const std::string& sourceName)
{
    std::vector<SegmentClass> classes;
    std::map<std::int64_t, std::pair<std::size_t, std::string>> seen; // id -> (line, name)
    bool firstDataLine = true;
    const std::vector<std::string_view> lines = splitLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string_view line = trimView(lines[i]);
        if (line.empty() || line.front() == '#')
            continue;
        const bool first = std::exchange(firstDataLine, false);
        const std::string where = sourceName + ":" + std::to_string(i + 1) + ": ";

        // Tab-separated lines split at tabs (so a name may hold spaces, and an empty column is a missing
        // name); other lines split at runs of blanks. The id is the first field, the name the second.
        std::vector<std::string_view> fields = splitOn(line, '\t');
        for (std::string_view& f : fields)
            f = trimView(f);
        if (fields.size() < 2 || fields[0].find(' ') != std::string_view::npos) {
            fields.clear();
            for (std::size_t pos = 0; pos < line.size();) {
                const std::size_t start = line.find_first_not_of(" \t", pos);
                if (start == std::string_view::npos)
                    break;
                const std::size_t end = std::min(line.find_first_of(" \t", start), line.size());
                fields.push_back(line.substr(start, end - start));
                pos = end;
            }
        }
        const std::string_view idText = fields.front();
        const std::string name(fields.size() > 1 ? fields[1] : std::string_view());

        std::int64_t id = 0;
        switch (parseInt64(idText, id)) {
        case IntParse::Ok:
            break;
        case IntParse::NotInteger:
            if (first)
                continue; // a header line such as "id<TAB>name<TAB>voxels"
            throw LoadError(where + "'" + std::string(idText) +
                            "' is not a label id (an integer); each line must read 'id<TAB>name', e.g. '5\tliver'");
        case IntParse::OutOfRange:
            throw LoadError(where + "label id '" + std::string(idText) +
                            "' is out of range; label ids are label-map values");
        }
        if (id < 0)
            throw LoadError(where + "label id " + std::to_string(id) +
                            " is negative; label ids are label-map values, 0 (background) or positive");
        if (name.empty())
            throw LoadError(where + "label id " + std::to_string(id) +
                            " has no name; each line must read 'id<TAB>name', e.g. '5\tliver'");
        if (id == 0)
            continue; // 0 is background, not a structure
        const auto [it, inserted] = seen.emplace(id, std::make_pair(i + 1, name));
        if (!inserted)
            throw LoadError(where + "label id " + std::to_string(id) + " is given twice (line " +
                            std::to_string(it->second.first) + ": '" + it->second.second + "', here: '" + name +
                            "'); give each label value one name");
        classes.push_back({id, name});
    }
    if (classes.empty())
        throw LoadError(sourceName + ": no classes found; expected one line 'id<TAB>name' per structure, e.g. "
                                     "'1\tspleen'");
    return classes;
}

std::vector<SegmentClass> readClassListFile(const std::filesystem::path& path)
{
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw LoadError(name + ": class list not found; check the path (expected a text file with one line "
                               "'id<TAB>name' per structure)");
    if (std::filesystem::is_directory(path, ec))
        throw LoadError(name + ": is a folder, not a class list; choose the text file with one line 'id<TAB>name' "
                               "per structure");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw LoadError(name + ": cannot open the class list for reading; check its permissions");
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad())
        throw LoadError(name + ": reading the class list failed; check that the file is intact and readable");
    return parseClassList(content.str(), name);
}

std::vector<SegmentClass> parseTotalSegmentatorExtension(std::string_view xml, const std::string& sourceName)
{
    // NIfTI extensions are padded to a multiple of 16 bytes, usually with NULs.
    while (!xml.empty() && (xml.back() == '\0' || isAsciiSpace(xml.back())))
        xml.remove_suffix(1);
    while (!xml.empty() && (xml.front() == '\0' || isAsciiSpace(xml.front())))
        xml.remove_prefix(1);
    const std::string hint = "; the label names can instead be given as a class list file ('id<TAB>name' lines)";
    if (xml.empty())
        throw LoadError(sourceName +
                        ": the NIfTI header extension is empty, so it holds no TotalSegmentator label "
                        "table" +
                        hint);

    const auto lineOf = [&](std::ptrdiff_t offset) {
        const auto end = xml.begin() + std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(xml.size()));
        return std::to_string(1 + std::count(xml.begin(), end, '\n'));
    };
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default);
    if (!parsed)
        throw LoadError(sourceName + ":" + lineOf(parsed.offset) + ": the NIfTI header extension is not valid XML (" +
                        parsed.description() + "), so its label table cannot be read" + hint);

    // Every <Label Key="..."> anywhere in the document, in document order.
    struct LabelCollector : pugi::xml_tree_walker {
        std::vector<pugi::xml_node> labels;
        bool for_each(pugi::xml_node& node) override
        {
            if (node.type() == pugi::node_element && std::string_view(node.name()) == "Label" && node.attribute("Key"))
                labels.push_back(node);
            return true;
        }
    } collector;
    doc.traverse(collector);

    std::vector<SegmentClass> classes;
    std::map<std::int64_t, std::string> seen;
    for (const pugi::xml_node& node : collector.labels) {
        const std::string where = sourceName + ":" + lineOf(node.offset_debug()) + ": ";
        const std::string keyText(trimView(node.attribute("Key").value()));
        std::int64_t id = 0;
        if (parseInt64(keyText, id) != IntParse::Ok || id < 0)
            throw LoadError(where + "<Label Key=\"" + keyText +
                            "\"> is not a label value (an integer >= 0); the label table is damaged" + hint);
        std::string name;
        for (const pugi::xml_node child : node.children())
            if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata)
                name += child.value();
        name = std::string(trimView(name));
        if (id == 0 || toLowerAscii(name) == "background")
            continue;
        if (const auto [it, inserted] = seen.emplace(id, name); !inserted)
            throw LoadError(where + "label value " + keyText + " is given twice ('" + it->second + "' and '" + name +
                            "'); the label table is damaged" + hint);
        classes.push_back({id, name});
    }
    if (classes.empty())
        throw LoadError(sourceName +
                        ": the NIfTI header extension holds no TotalSegmentator label table (no <Label Key=\"...\"> "
                        "element naming a structure)" +
                        hint);
    return classes;
}

std::string captionForClass(const std::string& className)
{
    if (const TableEntry* e = classTable().find(className))
        return e->caption;
    return generatedCaption(className);
}

bool isKnownTotalSegmentatorClass(const std::string& className)
{
    return classTable().find(className) != nullptr;
}

void checkTotalSegmentatorTextKeys(const TotalSegmentatorTexts& texts)
{
    checkTextKeys(classTable(), texts);
}

Anatomy buildTotalSegmentatorAnatomy(const std::vector<SegmentClass>& classes)
{
    const ClassTable& table = classTable();

    // Sort classes into their system, known ones in table order, unknown ones by id.
    struct Placed {
        const SegmentClass* cls;
        const TableEntry* entry; // null for an unknown class
    };
    std::vector<Placed> known, unknown;
    std::map<std::int64_t, const SegmentClass*> byId;
    for (const SegmentClass& c : classes) {
        if (c.id < 0)
            throw LoadError("TotalSegmentator classes: label id " + std::to_string(c.id) + " ('" + c.name +
                            "') is negative; label ids are label-map values, 0 (background) or positive");
        if (c.id == 0)
            continue; // background
        if (const auto [it, inserted] = byId.emplace(c.id, &c); !inserted)
            throw LoadError("TotalSegmentator classes: label id " + std::to_string(c.id) + " is given twice ('" +
                            it->second->name + "' and '" + c.name + "'); give each label value one name");
        const TableEntry* e = table.find(c.name);
        (e ? known : unknown).push_back({&c, e});
    }
    std::sort(known.begin(), known.end(), [](const Placed& a, const Placed& b) {
        return std::pair(a.entry->order, a.cls->id) < std::pair(b.entry->order, b.cls->id);
    });
    std::sort(unknown.begin(), unknown.end(), [](const Placed& a, const Placed& b) { return a.cls->id < b.cls->id; });

    // System groups in display order; the last one is "Other structures".
    std::vector<std::string> systemNames(kSystemOrder.begin(), kSystemOrder.end());
    for (const std::string& s : table.systems)
        if (s != kOtherSystem && std::find(systemNames.begin(), systemNames.end(), s) == systemNames.end())
            systemNames.push_back(s);
    std::vector<AnatomyGroup> systems;
    for (const std::string& s : systemNames) {
        systems.push_back(makeGroup(s));
        // The lens role (Anatomy.hpp): bones and muscles are context, the organ systems focus.
        systems.back().role = s == "Skeletal system" || s == "Muscular system" ? AnatomyRole::Context
                              : std::find(kSystemOrder.begin(), kSystemOrder.end(), s) != kSystemOrder.end()
                                  ? AnatomyRole::Focus
                                  : AnatomyRole::Unspecified;
    }
    systems.push_back(makeGroup(kOtherGroup)); // no role: guessed from each name

    for (const Placed& p : known) {
        const auto sys = std::find(systemNames.begin(), systemNames.end(), p.entry->system);
        AnatomyGroup* group = &systems[static_cast<std::size_t>(sys - systemNames.begin())]; // end() = Other
        for (const std::string& sub : p.entry->subgroups)
            group = &childGroup(*group, sub);
        group->labels.push_back(knownLabel(*p.cls, *p.entry));
    }
    std::size_t generated = 0;
    for (const Placed& p : unknown)
        systems.back().labels.push_back(unknownLabel(*p.cls, generated++));

    Anatomy anatomy;
    anatomy.root = makeGroup(kRootGroup);
    // Subgroups exist only once a label was put in them, so only system groups can be empty.
    for (AnatomyGroup& g : systems)
        if (!g.labels.empty() || !g.groups.empty())
            anatomy.root.groups.push_back(std::move(g));
    return anatomy;
}

} // namespace ves
