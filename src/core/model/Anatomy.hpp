#pragma once
// The anatomy description (feature D1): a tree of groups (body systems) and labels (structures).
// XML format of the thesis, extended with optional colour, opacity, synonyms and localized text:
//   <group><name>Digestive system</name><name lang="la">Systema digestorium</name><info>...</info>
//     <label><id>5</id><caption>Liver</caption><caption lang="la">Hepar</caption>
//       <info>...</info><color>#a0522d</color><opacity>0.8</opacity><synonym>Hepar</synonym>
//       <synonym lang="de">Leber</synonym><state>visible</state>
//     </label>
// <state> (visible, ghosted or hidden) is the state the structure starts in; default visible.
//   </group>
// <role>context</role> or <role>focus</role>, in a <group> or a <label>, says what the structure
// is for the focus lens and importance-aware composition: context (skin, fat, muscle, bone: what
// covers and surrounds) gets a low default importance, focus (organs, vessels) a high one. A
// label without a role takes that of its nearest group with one; without any, resolveRoles
// guesses from the names (see there).
// A caption, name, info or synonym without `lang` is the default (English) text. The format is
// documented in docs/ANATOMY_FORMAT.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

// Text in several languages; the entry with key "" is the default (English).
using LocalizedText = std::map<std::string, std::string>;
std::string localized(const LocalizedText& text, const std::string& language);
// Lists of names in several languages (synonyms); key "" is the default (English) list.
using LocalizedList = std::map<std::string, std::vector<std::string>>;
// The list in `language`; when it has none there, the default list (possibly empty).
std::vector<std::string> localized(const LocalizedList& lists, const std::string& language);

// What a structure is to the focus lens: see the <role> element above.
enum class AnatomyRole { Unspecified, Context, Focus };
std::string toString(AnatomyRole role); // "", "context" or "focus"

struct AnatomyLabel {
    std::int64_t id = 0;
    LocalizedText caption;
    LocalizedText info;
    std::optional<glm::vec3> color; // linear 0..1 RGB
    std::optional<float> opacity;   // 0..1
    LocalizedList synonyms;         // other names per language, for search and the info box
    std::string initialState;       // "", "visible", "ghosted" or "hidden"
    AnatomyRole role = AnatomyRole::Unspecified;
    bool generated = false; // created for a label value the description lacked
    bool empty = false;     // described, but absent from the label map
    int sourceLine = 0;

    const std::string& defaultCaption() const;
    // Synonyms of every language, default language first (what search matches).
    std::vector<std::string> allSynonyms() const;
};

struct AnatomyGroup {
    LocalizedText name;
    LocalizedText info;
    std::vector<AnatomyGroup> groups;
    std::vector<AnatomyLabel> labels;
    AnatomyRole role = AnatomyRole::Unspecified; // for every structure inside that has none of its own
    int sourceLine = 0;

    const std::string& defaultName() const;
};

struct Anatomy {
    AnatomyGroup root;

    const AnatomyLabel* findLabel(std::int64_t id) const;
    AnatomyLabel* findLabel(std::int64_t id);
    // findLabel for every id at once (one walk, not one per segment: a map may hold 65535
    // labels): the first label of each id in document order. Valid while the tree is unchanged.
    std::unordered_map<std::int64_t, const AnatomyLabel*> labelIndex() const;
    // Visits every label depth-first, in document order.
    void forEachLabel(const std::function<void(const AnatomyLabel&)>& visit) const;
    void forEachLabel(const std::function<void(AnatomyLabel&)>& visit);
    std::size_t labelCount() const;
    // Languages that occur in any caption (always contains "" for the default).
    std::vector<std::string> languages() const;
};

// A label map holds at most 65535 structures (segment indices are 16 bit), so no description
// needs more labels; the file limit keeps a hostile file from exhausting memory in the parser.
inline constexpr std::size_t kMaxAnatomyLabels = 65535;
inline constexpr std::uintmax_t kMaxAnatomyFileBytes = std::uintmax_t(64) << 20;

// Parses the XML text. `sourceName` is used in error messages ("FILE:LINE: problem").
// Throws LoadError for malformed XML, duplicate ids, missing captions, non-integer or
// out-of-range ids and more than kMaxAnatomyLabels labels.
Anatomy parseAnatomyXml(std::string_view xml, const std::string& sourceName);
// Also rejects files above kMaxAnatomyFileBytes before reading them.
Anatomy readAnatomyFile(const std::filesystem::path& path);
std::string writeAnatomyXml(const Anatomy& anatomy);

// The role of every label (by id), never Unspecified: the label's own <role>, else that of its
// nearest enclosing group with one, else a guess from the default-language names of the label and
// its groups: skin, integument, fat, adipose, muscle, muscular, skeleton, skeletal, bone,
// vertebra, rib, cartilage, disc or tendon make it context; anything else (organs, vessels,
// glands, nerves, unnamed structures) is focus.
std::map<std::int64_t, AnatomyRole> resolveRoles(const Anatomy& anatomy);

struct LabelMap;
// Reconciles a description with a label map: label values missing from the description get
// generated entries (in a group "Unnamed structures"), described labels absent from the map are
// kept and marked empty.
void reconcileAnatomyWithLabels(Anatomy& anatomy, const LabelMap& labels);

// Distinct, readable colour for the n-th generated structure (golden-angle hue walk).
glm::vec3 distinctColor(std::size_t n);

} // namespace ves
