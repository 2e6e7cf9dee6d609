#include "core/model/Anatomy.hpp"
#include "TestUtil.hpp"
#include "core/Error.hpp"
#include "core/Resources.hpp"
#include "core/model/Scene.hpp"

using namespace ves;
using namespace ves::test;

namespace {
const char* kThesisExample = R"(<group>
  <name>top Level</name>
  <info>the top level item</info>
  <group>
    <name>node</name>
    <info>the node item</info>
    <label>
      <id>0</id>
      <caption>leaf</caption>
      <info>the leaf item</info>
    </label>
  </group>
</group>)";
} // namespace

TEST(Anatomy, ReadsTheThesisExample)
{
    const Anatomy a = parseAnatomyXml(kThesisExample, "example.xml");
    EXPECT_EQ(a.root.defaultName(), "top Level");
    ASSERT_EQ(a.root.groups.size(), 1u);
    ASSERT_EQ(a.root.groups[0].labels.size(), 1u);
    EXPECT_EQ(a.root.groups[0].labels[0].defaultCaption(), "leaf");
    EXPECT_EQ(localized(a.root.groups[0].labels[0].info, ""), "the leaf item");
}

TEST(Anatomy, ExtensionsRoundTrip)
{
    const char* xml = R"(<group><name>Digestive</name><name lang="la">Systema digestorium</name>
      <label><id>5</id><caption>Oesophagus</caption><caption lang="sv">Matstrupe</caption>
        <caption lang="de">Ösophagus</caption><color>#a0522d</color><opacity>0.25</opacity>
        <synonym>Esophagus</synonym><synonym>Gullet</synonym><state>ghosted</state></label></group>)";
    const Anatomy a = parseAnatomyXml(xml, "x.xml");
    const Anatomy b = parseAnatomyXml(writeAnatomyXml(a), "written.xml");
    const AnatomyLabel* l = b.findLabel(5);
    ASSERT_NE(l, nullptr);
    EXPECT_EQ(localized(l->caption, "sv"), "Matstrupe");
    EXPECT_EQ(localized(l->caption, "de"), "Ösophagus");
    EXPECT_EQ(localized(l->caption, "fr"), "Oesophagus"); // falls back to the default
    EXPECT_EQ(localized(b.root.name, "la"), "Systema digestorium");
    ASSERT_TRUE(l->color);
    EXPECT_NEAR(l->color->r, 0xa0 / 255.0, 1e-6);
    EXPECT_FLOAT_EQ(*l->opacity, 0.25f);
    EXPECT_EQ(l->synonyms.at(""), (std::vector<std::string>{"Esophagus", "Gullet"}));
    EXPECT_EQ(b.languages(), (std::vector<std::string>{"", "de", "sv"}));
    EXPECT_EQ(l->initialState, "ghosted");
}

TEST(Anatomy, SynonymsAndInfoPerLanguageRoundTrip)
{
    const char* xml = R"(<group><name>Body</name>
      <label><id>5</id><caption>Liver</caption><caption lang="de">Leber</caption>
        <info>The largest internal organ.</info><info lang="sv">Kroppens största inre organ.</info>
        <synonym>Hepar</synonym><synonym lang="de">Hepar</synonym><synonym lang="sv">Levern</synonym>
        <synonym lang="de">Jecur</synonym></label></group>)";
    const Anatomy b = parseAnatomyXml(writeAnatomyXml(parseAnatomyXml(xml, "x.xml")), "written.xml");
    const AnatomyLabel* l = b.findLabel(5);
    ASSERT_NE(l, nullptr);
    EXPECT_EQ(l->synonyms.at(""), (std::vector<std::string>{"Hepar"}));
    EXPECT_EQ(l->synonyms.at("de"), (std::vector<std::string>{"Hepar", "Jecur"}));
    EXPECT_EQ(l->synonyms.at("sv"), (std::vector<std::string>{"Levern"}));
    // Search sees every language, the default first.
    EXPECT_EQ(l->allSynonyms(), (std::vector<std::string>{"Hepar", "Hepar", "Jecur", "Levern"}));
    EXPECT_EQ(localized(l->info, "sv"), "Kroppens största inre organ.");
    EXPECT_EQ(localized(l->info, "de"), "The largest internal organ."); // no German text: English
}

TEST(Anatomy, ErrorsNameTheLine)
{
    struct Case {
        std::string xml, line, fragment;
    };
    const std::vector<Case> cases = {
        {"<group>\n<name>x</name>\n<label><id>1</id>\n</group>", ":4:", "malformed XML"},
        {"<group>\n<label><id>1</id><caption>a</caption></label>\n<label><id>1</id><caption>b</caption></label></"
         "group>",
         ":3:", "duplicate label id 1"},
        {"<group>\n\n<label><id>2</id></label></group>", ":3:", "no <caption>"},
        {"<group>\n<label><id>two</id><caption>a</caption></label></group>", ":2:", "not an integer"},
        {"<group>\n<label><id>1.5</id><caption>a</caption></label></group>", ":2:", "not an integer"},
        {"<group>\n<label><caption>a</caption></label></group>", ":2:", "no <id>"},
        {"<group>\n<label><id>3</id><caption>a</caption><color>red</color></label></group>", ":2:", "colour"},
        {"<group>\n<label><id>3</id><caption>a</caption><opacity>2</opacity></label></group>", ":2:", "opacity"},
        {"<group>\n<label><id>3</id><caption>a</caption><state>gone</state></label></group>", ":2:", "state"},
        {"<group/><group/>", "", "one root"},
        {"<labels/>", ":1:", "expected <group>"},
    };
    for (const Case& c : cases)
        expectThrowsWith([&] { parseAnatomyXml(c.xml, "bad.xml"); }, {"bad.xml" + c.line, c.fragment});
}

TEST(Anatomy, DeepNestingIsRejectedNotACrash)
{
    std::string xml;
    for (int i = 0; i < 100000; ++i)
        xml += "<group>";
    for (int i = 0; i < 100000; ++i)
        xml += "</group>";
    expectThrowsWith([&] { parseAnatomyXml(xml, "deep.xml"); }, {"deep.xml", "nested"});
}

TEST(Anatomy, MissingFile)
{
    expectThrowsWith([] { readAnatomyFile("/nonexistent/a.xml"); }, {"/nonexistent/a.xml", "cannot open"});
}

TEST(Anatomy, ReconcileGeneratesEntriesAndMarksEmptyOnes)
{
    Anatomy a = parseAnatomyXml("<group><name>b</name><label><id>1</id><caption>Liver</caption></label>"
                                "<label><id>9</id><caption>Spleen</caption></label></group>",
                                "x");
    VolumeGrid g;
    g.dims = {3, 1, 1};
    const LabelMap map = makeLabelMap(g, ScalarType::UInt8, {0, 1, 42}, "m");
    reconcileAnatomyWithLabels(a, map);
    EXPECT_FALSE(a.findLabel(1)->empty);
    EXPECT_TRUE(a.findLabel(9)->empty);
    ASSERT_NE(a.findLabel(42), nullptr);
    EXPECT_TRUE(a.findLabel(42)->generated);
    EXPECT_EQ(a.findLabel(42)->defaultCaption(), "Structure 42");
}

TEST(Anatomy, EmbeddedPhantomDescriptionParses)
{
    const Anatomy a = parseAnatomyXml(anatomyResource("phantom.xml"), "phantom.xml");
    EXPECT_GE(a.labelCount(), 25u);
    EXPECT_GE(a.root.groups.size(), 6u);
}

TEST(Anatomy, ACarriageReturnReferenceSurvivesTheRoundTrip)
{
    // Found by fuzzing (tests/fuzz/regressions/anatomy): &#13; gave a CR that the writer wrote
    // literally and XML reads back as LF, so a saved description read back differently.
    const std::string xml = "<group><name>top</name><label><id>5</id><caption>Liver</caption>"
                            "<info>line one&#13;line two</info></label></group>";
    const Anatomy first = parseAnatomyXml(xml, "cr.xml");
    const Anatomy second = parseAnatomyXml(writeAnatomyXml(first), "cr-again.xml");
    ASSERT_NE(second.findLabel(5), nullptr);
    EXPECT_EQ(localized(second.findLabel(5)->info, ""), localized(first.findLabel(5)->info, ""));
    EXPECT_EQ(writeAnatomyXml(second), writeAnatomyXml(first));
}

// Scene::forData, label requests and session files look every segment up through labelIndex (one
// walk for 65535 labels instead of one per segment): it must agree with findLabel, also for ids
// held twice (the parser refuses them, a tree built in code may not: the first in document order
// wins), and forData must take the described colours.
TEST(Anatomy, LabelIndexAgreesWithFindLabel)
{
    const char* xml = R"(<group><name>A</name><label><id>3</id><caption>first</caption></label>
      <group><name>B</name><label><id>7</id><caption>seven</caption><color>#ff0000</color></label>
      </group></group>)";
    Anatomy a = parseAnatomyXml(xml, "index.xml");
    AnatomyLabel duplicate;
    duplicate.id = 3;
    duplicate.caption[""] = "duplicate";
    ASSERT_EQ(a.root.groups.size(), 1u); // group B, after label 3 in document order
    a.root.groups.back().labels.push_back(duplicate);
    const auto index = a.labelIndex();
    EXPECT_EQ(index.size(), 2u);
    for (const std::int64_t id : {3, 7, 9})
        EXPECT_EQ(index.contains(id) ? index.at(id) : nullptr, a.findLabel(id)) << id;
    EXPECT_EQ(index.at(3)->defaultCaption(), "first");

    VolumeGrid grid;
    grid.dims = {4, 1, 1};
    const LabelMap map = makeLabelMap(grid, ScalarType::UInt8, {0, 3, 7, 8}, "m");
    const Scene scene = Scene::forData(&map, a);
    EXPECT_EQ(scene.segments[2].color, *a.findLabel(7)->color);
    EXPECT_EQ(scene.segments[3].color, distinctColor(3)); // 8 is not described
}

TEST(Anatomy, RolesAreParsedFromGroupsAndLabelsAndWrittenBack)
{
    const Anatomy a = parseAnatomyXml(R"(<group><name>Body</name>
      <group><name>Wall</name><role>context</role>
        <label><id>1</id><caption>Plate</caption></label>
        <label><id>2</id><caption>Special</caption><role>focus</role></label>
        <group><name>Inner</name><label><id>3</id><caption>Deep</caption></label></group>
      </group>
      <group><name>Organs</name><label><id>4</id><caption>Kidney</caption></label>
        <label><id>5</id><caption>Femur</caption></label></group>
      <group><name>Soft</name><label><id>6</id><caption>Subcutaneous fat</caption></label></group>
    </group>)",
                                      "roles.xml");
    const auto roles = resolveRoles(a);
    EXPECT_EQ(roles.at(1), AnatomyRole::Context); // from its group
    EXPECT_EQ(roles.at(2), AnatomyRole::Focus);   // its own role wins
    EXPECT_EQ(roles.at(3), AnatomyRole::Context); // inherited through a nested group
    EXPECT_EQ(roles.at(4), AnatomyRole::Focus);   // no role anywhere: an organ by name
    EXPECT_EQ(roles.at(5), AnatomyRole::Context); // no role anywhere: a bone by name
    EXPECT_EQ(roles.at(6), AnatomyRole::Context); // fat by name
    const Anatomy b = parseAnatomyXml(writeAnatomyXml(a), "written.xml");
    EXPECT_EQ(b.findLabel(2)->role, AnatomyRole::Focus);
    EXPECT_EQ(b.root.groups.at(0).role, AnatomyRole::Context);
    EXPECT_EQ(resolveRoles(b), roles);
    expectThrowsWith(
        [] {
            parseAnatomyXml(
                "<group><name>B</name><label><id>1</id><caption>X</caption><role>main</role></label></group>",
                "bad.xml");
        },
        {"bad.xml:1", "role 'main' is not context or focus"});
}
