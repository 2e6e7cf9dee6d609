#include "core/model/Anatomy.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include <pugixml.hpp>

#include "core/Error.hpp"
#include "core/model/Volume.hpp"
#include "core/util/Strings.hpp"
#include "core/util/TextFile.hpp"

namespace ves {

namespace {

const std::string kEmpty;

// Line numbers of byte offsets, from one scan of the text: counting newlines per node made a
// description of 10^5 labels take minutes (quadratic), a denial of service by file.
class LineIndex {
public:
    explicit LineIndex(std::string_view text)
    {
        for (std::size_t i = text.find('\n'); i != std::string_view::npos; i = text.find('\n', i + 1))
            m_breaks.push_back(static_cast<std::ptrdiff_t>(i));
    }
    int lineOf(std::ptrdiff_t offset) const
    {
        if (offset < 0)
            return 1;
        return 1 + static_cast<int>(std::lower_bound(m_breaks.begin(), m_breaks.end(), offset) - m_breaks.begin());
    }

private:
    std::vector<std::ptrdiff_t> m_breaks; // offsets of '\n'
};

// Trimmed copy of an element's text. CR and CRLF become LF, as XML does for literal line ends: a
// CR can only come from a character reference (&#13;), and writeAnatomyXml writes it literally,
// so without this it would read back as LF.
std::string trimmed(std::string_view s)
{
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    std::string out;
    for (std::size_t i = first; i <= last; ++i)
        if (s[i] != '\r')
            out += s[i];
        else if (s[i + 1] != '\n') // i < last here: s[last] is not whitespace
            out += '\n';
    return out;
}

struct Parser {
    LineIndex lines;
    std::string sourceName;
    std::set<std::int64_t> seenIds;

    int lineOf(const pugi::xml_node& node) const { return lines.lineOf(node.offset_debug()); }

    [[noreturn]] void fail(const pugi::xml_node& node, const std::string& problem) const
    {
        throw LoadError(sourceName + ":" + std::to_string(lineOf(node)) + ": " + problem);
    }

    LocalizedText readLocalized(const pugi::xml_node& parent, const char* tag) const
    {
        LocalizedText result;
        for (const pugi::xml_node node : parent.children(tag)) {
            const std::string lang = node.attribute("lang").as_string();
            if (result.count(lang))
                fail(node,
                     std::string("<") + tag + "> for language '" + (lang.empty() ? "default" : lang) + "' given twice");
            result[lang] = trimmed(node.text().get());
        }
        return result;
    }

    static glm::vec3 parseColor(const std::string& s, bool& ok)
    {
        ok = false;
        if (s.size() == 7 && s[0] == '#') {
            unsigned value = 0;
            const auto [ptr, ec] = std::from_chars(s.data() + 1, s.data() + 7, value, 16);
            if (ec != std::errc() || ptr != s.data() + 7)
                return {};
            ok = true;
            return glm::vec3((value >> 16) & 0xff, (value >> 8) & 0xff, value & 0xff) / 255.0f;
        }
        std::istringstream in(s);
        in.imbue(std::locale::classic());
        glm::vec3 c;
        if (!(in >> c.r >> c.g >> c.b))
            return {};
        std::string rest;
        if (in >> rest)
            return {};
        if (c.r > 1.0f || c.g > 1.0f || c.b > 1.0f)
            c /= 255.0f;
        ok = c.r >= 0.0f && c.g >= 0.0f && c.b >= 0.0f && c.r <= 1.0f && c.g <= 1.0f && c.b <= 1.0f;
        return c;
    }

    // <role> of a label or group; `what` names it in the message.
    AnatomyRole readRole(const pugi::xml_node& node, const std::string& what)
    {
        const pugi::xml_node r = node.child("role");
        if (!r)
            return AnatomyRole::Unspecified;
        const std::string text = trimmed(r.text().get());
        if (text == "context")
            return AnatomyRole::Context;
        if (text == "focus")
            return AnatomyRole::Focus;
        fail(r, what + ": role '" + text + "' is not context or focus");
    }

    AnatomyLabel readLabel(const pugi::xml_node& node)
    {
        AnatomyLabel label;
        label.sourceLine = lineOf(node);
        const pugi::xml_node idNode = node.child("id");
        if (!idNode)
            fail(node, "<label> has no <id>; every label needs the integer value it has in the label map");
        const std::string idText = trimmed(idNode.text().get());
        const auto [ptr, ec] = std::from_chars(idText.data(), idText.data() + idText.size(), label.id);
        if (ec == std::errc::result_out_of_range && ptr == idText.data() + idText.size())
            fail(idNode, "label id " + idText + " is out of range; ids are label-map values 0.." +
                             std::to_string(std::numeric_limits<std::int64_t>::max()));
        if (idText.empty() || ec != std::errc() || ptr != idText.data() + idText.size())
            fail(idNode, "label id '" + idText + "' is not an integer");
        if (label.id < 0)
            fail(idNode, "label id " + idText + " is negative; ids are label-map values >= 0");
        if (seenIds.size() >= kMaxAnatomyLabels)
            fail(node, "more than " + std::to_string(kMaxAnatomyLabels) +
                           " labels; a label map holds at most that many structures, so this description "
                           "cannot belong to one (split it, or remove the labels no data set uses)");
        if (!seenIds.insert(label.id).second)
            fail(idNode, "duplicate label id " + idText + "; each id may be described once");
        label.caption = readLocalized(node, "caption");
        if (!label.caption.count("") || label.caption.at("").empty())
            fail(node, "label " + idText + " has no <caption> (a <caption> without lang is required)");
        label.info = readLocalized(node, "info");
        if (const pugi::xml_node c = node.child("color")) {
            bool ok = false;
            label.color = parseColor(trimmed(c.text().get()), ok);
            if (!ok)
                fail(c, "label " + idText + ": colour '" + trimmed(c.text().get()) +
                            "' is neither #rrggbb nor three numbers in 0..1 or 0..255");
        }
        if (const pugi::xml_node o = node.child("opacity")) {
            const std::string s = trimmed(o.text().get());
            std::istringstream in(s);
            in.imbue(std::locale::classic());
            float value = -1.0f;
            in >> value;
            if (in.fail() || !in.eof() || !(value >= 0.0f && value <= 1.0f))
                fail(o, "label " + idText + ": opacity '" + s + "' is not a number in 0..1");
            label.opacity = value;
        }
        if (const pugi::xml_node st = node.child("state")) {
            label.initialState = trimmed(st.text().get());
            if (label.initialState != "visible" && label.initialState != "ghosted" && label.initialState != "hidden")
                fail(st, "label " + idText + ": state '" + label.initialState + "' is not visible, ghosted or hidden");
        }
        label.role = readRole(node, "label " + idText);
        for (const pugi::xml_node s : node.children("synonym"))
            if (const std::string t = trimmed(s.text().get()); !t.empty())
                label.synonyms[s.attribute("lang").as_string()].push_back(t);
        return label;
    }

    AnatomyGroup readGroup(const pugi::xml_node& node, int depth)
    {
        if (depth > 64)
            fail(node, "groups are nested more than 64 levels deep");
        AnatomyGroup group;
        group.sourceLine = lineOf(node);
        group.name = readLocalized(node, "name");
        group.info = readLocalized(node, "info");
        group.role = readRole(node, "group");
        for (const pugi::xml_node child : node.children()) {
            if (child.type() != pugi::node_element)
                continue;
            const std::string tag = child.name();
            if (tag == "group")
                group.groups.push_back(readGroup(child, depth + 1));
            else if (tag == "label")
                group.labels.push_back(readLabel(child));
            else if (tag != "name" && tag != "info" && tag != "role")
                fail(child, "unexpected element <" + tag +
                                "> in <group>; expected <name>, <info>, <role>, <group> or <label>");
        }
        return group;
    }
};

template <typename Label, typename Group, typename Visit> void visitLabels(Group& group, const Visit& visit)
{
    for (Label& label : group.labels)
        visit(label);
    for (Group& child : group.groups)
        visitLabels<Label>(child, visit);
}

void writeLocalized(pugi::xml_node parent, const char* tag, const LocalizedText& text)
{
    if (auto it = text.find(""); it != text.end())
        parent.append_child(tag).text().set(it->second.c_str());
    for (const auto& [lang, value] : text) {
        if (lang.empty())
            continue;
        pugi::xml_node n = parent.append_child(tag);
        n.append_attribute("lang").set_value(lang.c_str());
        n.text().set(value.c_str());
    }
}

std::string hexColor(const glm::vec3& c)
{
    char buf[8];
    const auto to8 = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", to8(c.r), to8(c.g), to8(c.b));
    return buf;
}

void writeGroup(pugi::xml_node node, const AnatomyGroup& group)
{
    writeLocalized(node, "name", group.name);
    writeLocalized(node, "info", group.info);
    if (group.role != AnatomyRole::Unspecified)
        node.append_child("role").text().set(toString(group.role).c_str());
    for (const AnatomyGroup& child : group.groups)
        writeGroup(node.append_child("group"), child);
    for (const AnatomyLabel& label : group.labels) {
        pugi::xml_node l = node.append_child("label");
        l.append_child("id").text().set(std::to_string(label.id).c_str());
        writeLocalized(l, "caption", label.caption);
        writeLocalized(l, "info", label.info);
        if (label.color)
            l.append_child("color").text().set(hexColor(*label.color).c_str());
        if (label.opacity) {
            std::ostringstream o;
            o.imbue(std::locale::classic());
            o << *label.opacity;
            l.append_child("opacity").text().set(o.str().c_str());
        }
        for (const auto& [lang, names] : label.synonyms) // "" (the default) sorts first
            for (const std::string& s : names) {
                pugi::xml_node n = l.append_child("synonym");
                if (!lang.empty())
                    n.append_attribute("lang").set_value(lang.c_str());
                n.text().set(s.c_str());
            }
        if (!label.initialState.empty())
            l.append_child("state").text().set(label.initialState.c_str());
        if (label.role != AnatomyRole::Unspecified)
            l.append_child("role").text().set(toString(label.role).c_str());
    }
}

} // namespace

std::string toString(AnatomyRole role)
{
    switch (role) {
    case AnatomyRole::Context:
        return "context";
    case AnatomyRole::Focus:
        return "focus";
    case AnatomyRole::Unspecified:
        break;
    }
    return {};
}

namespace {

// Context by name: what covers and holds the organs (see resolveRoles).
bool namesContext(const std::string& name)
{
    static const char* const kWords[] = {"skin",     "integument", "fat",     "adipose",  "muscle",  "muscular",
                                         "skeleton", "skeletal",   "bone",    "vertebra", "rib",     "cartilage",
                                         "disc",     "tendon",     "sternum", "clavicle", "scapula", "femur",
                                         "humerus",  "sacrum",     "pelvis",  "skull"};
    const std::string lower = toLowerAscii(name);
    return std::any_of(std::begin(kWords), std::end(kWords),
                       [&](const char* w) { return lower.find(w) != std::string::npos; });
}

// `nameHints`: whether the group's name counts as a hint (not for the root, which names the whole
// body or data set, never a tissue).
void resolveGroupRoles(const AnatomyGroup& group, AnatomyRole inherited, bool contextByName, bool nameHints,
                       std::map<std::int64_t, AnatomyRole>& out)
{
    if (group.role != AnatomyRole::Unspecified)
        inherited = group.role;
    contextByName = contextByName || (nameHints && namesContext(group.defaultName()));
    for (const AnatomyLabel& label : group.labels) {
        AnatomyRole role = label.role != AnatomyRole::Unspecified ? label.role : inherited;
        if (role == AnatomyRole::Unspecified)
            role = contextByName || namesContext(label.defaultCaption()) ? AnatomyRole::Context : AnatomyRole::Focus;
        out[label.id] = role;
    }
    for (const AnatomyGroup& child : group.groups)
        resolveGroupRoles(child, inherited, contextByName, true, out);
}

} // namespace

std::map<std::int64_t, AnatomyRole> resolveRoles(const Anatomy& anatomy)
{
    std::map<std::int64_t, AnatomyRole> roles;
    resolveGroupRoles(anatomy.root, AnatomyRole::Unspecified, false, false, roles);
    return roles;
}

std::string localized(const LocalizedText& text, const std::string& language)
{
    if (auto it = text.find(language); it != text.end() && !it->second.empty())
        return it->second;
    if (auto it = text.find(""); it != text.end())
        return it->second;
    return text.empty() ? std::string() : text.begin()->second;
}

std::vector<std::string> localized(const LocalizedList& lists, const std::string& language)
{
    if (auto it = lists.find(language); it != lists.end() && !it->second.empty())
        return it->second;
    if (auto it = lists.find(""); it != lists.end())
        return it->second;
    return {};
}

const std::string& AnatomyLabel::defaultCaption() const
{
    const auto it = caption.find("");
    return it == caption.end() ? kEmpty : it->second;
}

std::vector<std::string> AnatomyLabel::allSynonyms() const
{
    std::vector<std::string> all;
    for (const auto& [lang, names] : synonyms)
        all.insert(all.end(), names.begin(), names.end());
    return all;
}

const std::string& AnatomyGroup::defaultName() const
{
    const auto it = name.find("");
    return it == name.end() ? kEmpty : it->second;
}

const AnatomyLabel* Anatomy::findLabel(std::int64_t id) const
{
    const AnatomyLabel* found = nullptr;
    forEachLabel([&](const AnatomyLabel& l) {
        if (l.id == id && !found)
            found = &l;
    });
    return found;
}

std::unordered_map<std::int64_t, const AnatomyLabel*> Anatomy::labelIndex() const
{
    std::unordered_map<std::int64_t, const AnatomyLabel*> index;
    forEachLabel([&](const AnatomyLabel& l) { index.try_emplace(l.id, &l); });
    return index;
}

AnatomyLabel* Anatomy::findLabel(std::int64_t id)
{
    return const_cast<AnatomyLabel*>(std::as_const(*this).findLabel(id));
}

void Anatomy::forEachLabel(const std::function<void(const AnatomyLabel&)>& visit) const
{
    visitLabels<const AnatomyLabel>(root, visit);
}

void Anatomy::forEachLabel(const std::function<void(AnatomyLabel&)>& visit)
{
    visitLabels<AnatomyLabel>(root, visit);
}

std::size_t Anatomy::labelCount() const
{
    std::size_t n = 0;
    forEachLabel([&](const AnatomyLabel&) { ++n; });
    return n;
}

std::vector<std::string> Anatomy::languages() const
{
    std::set<std::string> langs{""};
    forEachLabel([&](const AnatomyLabel& l) {
        for (const auto& [lang, text] : l.caption)
            langs.insert(lang);
    });
    return {langs.begin(), langs.end()};
}

Anatomy parseAnatomyXml(std::string_view xml, const std::string& sourceName)
{
    pugi::xml_document doc;
    const pugi::xml_parse_result result =
        doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!result)
        throw LoadError(sourceName + ":" + std::to_string(LineIndex(xml).lineOf(result.offset)) +
                        ": malformed XML: " + result.description());
    std::vector<pugi::xml_node> roots;
    for (const pugi::xml_node n : doc.children())
        if (n.type() == pugi::node_element)
            roots.push_back(n);
    if (roots.size() != 1)
        throw LoadError(sourceName + ": an anatomy description has exactly one root <group>, found " +
                        std::to_string(roots.size()) + " root elements");
    Parser parser{LineIndex(xml), sourceName, {}};
    if (std::string(roots[0].name()) != "group")
        parser.fail(roots[0], std::string("root element is <") + roots[0].name() + ">, expected <group>");
    Anatomy anatomy;
    anatomy.root = parser.readGroup(roots[0], 0);
    return anatomy;
}

Anatomy readAnatomyFile(const std::filesystem::path& path)
{
    return parseAnatomyXml(readTextFile(path, "anatomy description", kMaxAnatomyFileBytes), path.string());
}

std::string writeAnatomyXml(const Anatomy& anatomy)
{
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version").set_value("1.0");
    decl.append_attribute("encoding").set_value("UTF-8");
    writeGroup(doc.append_child("group"), anatomy.root);
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
    return out.str();
}

glm::vec3 distinctColor(std::size_t n)
{
    // Golden-angle hue walk with alternating lightness: neighbours in sequence differ strongly.
    const double hue = std::fmod(static_cast<double>(n) * 137.50776405, 360.0) / 60.0;
    const double s = 0.55, v = (n % 2) ? 0.75 : 0.92;
    const double c = v * s, x = c * (1.0 - std::abs(std::fmod(hue, 2.0) - 1.0)), m = v - c;
    glm::dvec3 rgb;
    switch (static_cast<int>(hue)) {
    case 0:
        rgb = {c, x, 0};
        break;
    case 1:
        rgb = {x, c, 0};
        break;
    case 2:
        rgb = {0, c, x};
        break;
    case 3:
        rgb = {0, x, c};
        break;
    case 4:
        rgb = {x, 0, c};
        break;
    default:
        rgb = {c, 0, x};
        break;
    }
    return glm::vec3(rgb + m);
}

void reconcileAnatomyWithLabels(Anatomy& anatomy, const LabelMap& labels)
{
    std::set<std::int64_t> present(labels.labelValues.begin() + 1, labels.labelValues.end());
    std::set<std::int64_t> described; // findLabel per value would be quadratic for 65535 structures
    anatomy.forEachLabel([&](AnatomyLabel& l) {
        l.empty = !present.count(l.id);
        described.insert(l.id);
    });
    AnatomyGroup unnamed;
    unnamed.name[""] = "Unnamed structures";
    unnamed.info[""] = "Label values found in the label map that the anatomy description does not name.";
    std::size_t n = 0;
    for (const std::int64_t value : present) {
        if (described.count(value))
            continue;
        AnatomyLabel l;
        l.id = value;
        l.caption[""] = "Structure " + std::to_string(value);
        l.generated = true;
        l.color = distinctColor(n++);
        unnamed.labels.push_back(std::move(l));
    }
    if (!unnamed.labels.empty())
        anatomy.root.groups.push_back(std::move(unnamed));
}

} // namespace ves
