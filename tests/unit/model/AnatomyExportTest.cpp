// Tests of the effective anatomy description (vesalius-render --anatomy-out, core/model/AnatomyExport):
// written as XML and loaded back as the anatomy of the same data, it gives the same captions, info,
// synonyms, colours and states, for the phantom and for a TotalSegmentator data set.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestUtil.hpp"
#include "core/io/AtomicFile.hpp"
#include "core/io/Dataset.hpp"
#include "core/model/AnatomyExport.hpp"

using namespace ves;
using namespace ves::test;

namespace {

// What a reader sees of a label: the texts in every language.
void expectSameTexts(const Anatomy& expected, const Anatomy& actual)
{
    EXPECT_EQ(actual.labelCount(), expected.labelCount());
    expected.forEachLabel([&](const AnatomyLabel& e) {
        SCOPED_TRACE(e.defaultCaption());
        const AnatomyLabel* a = actual.findLabel(e.id);
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->caption, e.caption);
        EXPECT_EQ(a->info, e.info);
        EXPECT_EQ(a->synonyms, e.synonyms);
        EXPECT_EQ(a->role, e.role);
    });
    EXPECT_EQ(actual.root.name, expected.root.name);
    EXPECT_EQ(actual.root.info, expected.root.info);
    ASSERT_EQ(actual.root.groups.size(), expected.root.groups.size());
    for (std::size_t g = 0; g < expected.root.groups.size(); ++g) {
        EXPECT_EQ(actual.root.groups[g].name, expected.root.groups[g].name);
        EXPECT_EQ(actual.root.groups[g].info, expected.root.groups[g].info);
    }
}

// Segment by segment: the same structure, state, colour (to the 8 bits of #rrggbb) and opacity.
void expectSameStates(const Scene& expected, const Scene& actual)
{
    ASSERT_EQ(actual.segments.size(), expected.segments.size());
    for (std::size_t s = 1; s < expected.segments.size(); ++s) {
        SCOPED_TRACE(s);
        const SegmentState& e = expected.segments[s];
        const SegmentState& a = actual.segments[s];
        EXPECT_EQ(a.labelValue, e.labelValue);
        EXPECT_EQ(a.visibility, e.visibility);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(a.color[c], e.color[c], 0.5f / 255.0f);
        EXPECT_NEAR(a.opacityPerMm, e.opacityPerMm, 1e-6);
    }
}

} // namespace

TEST(AnatomyExport, PhantomRoundTripsWithSceneStates)
{
    DatasetSpec spec;
    spec.phantom = true;
    spec.phantomVoxelMm = 8.0;
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    ASSERT_TRUE(data.labels);
    Scene scene = makeInitialScene(data);
    // Edits as a session or --hide/--ghost make them: liver hidden, lung ghosted, spleen recoloured.
    const int liver = scene.segmentOfLabel(38), lung = scene.segmentOfLabel(25), spleen = scene.segmentOfLabel(35);
    ASSERT_GT(liver, 0);
    ASSERT_GT(lung, 0);
    ASSERT_GT(spleen, 0);
    scene.segments[static_cast<std::size_t>(liver)].visibility = SegmentVisibility::Hidden;
    scene.segments[static_cast<std::size_t>(lung)].visibility = SegmentVisibility::Ghosted;
    scene.segments[static_cast<std::size_t>(spleen)].color = {0.2f, 0.4f, 0.6f};
    scene.segments[static_cast<std::size_t>(spleen)].opacityPerMm = 0.25;

    const std::string xml = writeAnatomyXml(effectiveAnatomy(data.anatomy, scene));
    Anatomy back = parseAnatomyXml(xml, "effective.xml");
    reconcileAnatomyWithLabels(back, *data.labels);
    expectSameTexts(data.anatomy, back);
    expectSameStates(scene, Scene::forData(&*data.labels, back));
    EXPECT_EQ(back.findLabel(38)->initialState, "hidden");
    EXPECT_EQ(back.findLabel(35)->color.value(), glm::vec3(51, 102, 153) / 255.0f);
    // Written again it is the same document: nothing is lost or added on the way.
    EXPECT_EQ(writeAnatomyXml(effectiveAnatomy(back, Scene::forData(&*data.labels, back))), xml);
}

TEST(AnatomyExport, TotalSegmentatorDataSetRoundTripsThroughAFile)
{
    TempDir dir;
    VolumeGrid g;
    g.dims = {4, 3, 2};
    g.voxelToWorld = glm::dmat4(1.0);
    writeVolume(rampVolume(g.dims, g.voxelToWorld), dir / "ct.nii");
    std::vector<std::int64_t> raw(24, 0);
    raw[0] = raw[1] = 5;
    raw[2] = 1;
    raw[3] = 77; // a value the class list does not name: a generated "Structure 77"
    writeLabelMap(makeLabelMap(g, ScalarType::UInt8, raw, "t"), dir / "seg.nii");
    writeText(dir / "classes.tsv", "1\tspleen\n5\tliver\n6\tstomach\n");
    DatasetSpec spec;
    spec.ct = dir / "ct.nii";
    spec.labels = dir / "seg.nii";
    spec.classes = dir / "classes.tsv";
    Diagnostics d;
    const Dataset data = loadDataset(spec, d);
    Scene scene = makeInitialScene(data);
    scene.segments[static_cast<std::size_t>(scene.segmentOfLabel(1))].visibility = SegmentVisibility::Ghosted;

    writeFileAtomically(dir / "effective.xml", writeAnatomyXml(effectiveAnatomy(data.anatomy, scene)));
    DatasetSpec again;
    again.ct = spec.ct;
    again.labels = spec.labels;
    again.anatomy = dir / "effective.xml"; // the description instead of the class list
    const Dataset back = loadDataset(again, d);
    expectSameTexts(data.anatomy, back.anatomy);
    expectSameStates(scene, makeInitialScene(back));
    // The stomach has no voxel: kept, with its description, and still marked absent.
    ASSERT_NE(back.anatomy.findLabel(6), nullptr);
    EXPECT_TRUE(back.anatomy.findLabel(6)->empty);
    EXPECT_EQ(back.anatomy.findLabel(77)->defaultCaption(), "Structure 77");
    EXPECT_EQ(localized(back.anatomy.findLabel(5)->caption, "de"), "Leber");
}
