// Peeling: the layer of each structure from its body system, the layers present, and the states
// at every slider position, against tables written out by hand; on the phantom, each layer in turn.
#include <gtest/gtest.h>

#include "core/model/Peeling.hpp"
#include "core/phantom/Phantom.hpp"

using namespace ves;

namespace {

constexpr SegmentVisibility V = SegmentVisibility::Visible, G = SegmentVisibility::Ghosted,
                            H = SegmentVisibility::Hidden;

// Segment s + 1 has label value kValues[s]: skin, fat, a muscle, a bone, the liver, one outside
// every system, and one the description lacks.
const char* kXml = R"(<group><name>Body</name>
  <label><id>60</id><caption>Free structure</caption></label>
  <group><name>Integumentary system</name>
    <label><id>10</id><caption>Skin</caption></label>
    <label><id>11</id><caption>Subcutaneous FAT</caption></label>
  </group>
  <group><name>Muscular system</name><group><name>Back</name>
    <label><id>20</id><caption>Erector spinae</caption></label></group>
  </group>
  <group><name>Skeletal system</name><label><id>30</id><caption>Femur</caption></label></group>
  <group><name>Digestive system</name><label><id>40</id><caption>Liver</caption></label></group>
</group>)";

Scene sceneOf(const std::vector<std::int64_t>& values)
{
    Scene scene;
    scene.segments.resize(values.size() + 1);
    for (std::size_t s = 0; s < values.size(); ++s)
        scene.segments[s + 1].labelValue = values[s];
    return scene;
}

} // namespace

TEST(Peeling, LayersFollowTheBodySystems)
{
    const Anatomy anatomy = parseAnatomyXml(kXml, "peel.xml");
    const Scene scene = sceneOf({10, 11, 20, 30, 40, 60, 99});
    const std::vector<PeelLayer> layers = peelLayers(scene, anatomy);
    const std::vector<PeelLayer> expected{PeelLayer::Skin,     PeelLayer::Skin,   PeelLayer::Fat,    PeelLayer::Muscle,
                                          PeelLayer::Skeleton, PeelLayer::Organs, PeelLayer::Organs, PeelLayer::Organs};
    EXPECT_EQ(layers, expected); // segment 0 (unlabelled) with the skin; 60 and 99 are organs
    EXPECT_EQ(presentLayers(layers), (std::vector<PeelLayer>{PeelLayer::Skin, PeelLayer::Fat, PeelLayer::Muscle,
                                                             PeelLayer::Skeleton, PeelLayer::Organs}));
    EXPECT_EQ(presentLayers({PeelLayer::Organs, PeelLayer::Muscle}),
              (std::vector<PeelLayer>{PeelLayer::Muscle, PeelLayer::Organs}));
    EXPECT_EQ(toString(PeelLayer::Muscle), "muscles");
}

TEST(Peeling, EachPositionGhostsThenHidesTheNextLayer)
{
    // Segments: skin, muscle, organ, an organ hidden and a muscle ghosted in the base.
    const std::vector<PeelLayer> layers{PeelLayer::Skin, PeelLayer::Muscle, PeelLayer::Organs, PeelLayer::Organs,
                                        PeelLayer::Muscle};
    const std::vector<PeelLayer> present = presentLayers(layers); // skin, muscles, organs
    const VisibilityStates base{V, V, V, H, G};
    const std::vector<VisibilityStates> byPosition{
        {V, V, V, H, G}, // 0: as it was
        {G, V, V, H, G}, // 1: skin ghosted
        {H, V, V, H, G}, // 2: skin hidden
        {H, G, V, H, G}, // 3: muscles ghosted
        {H, H, V, H, H}, // 4: muscles hidden (the ghosted one too)
        {H, H, G, H, H}, // 5: organs ghosted; the hidden one stays hidden
        {H, H, H, H, H}, // 6: everything gone
    };
    for (int p = 0; p < static_cast<int>(byPosition.size()); ++p)
        EXPECT_EQ(peeledStates(base, layers, present, p), byPosition[static_cast<std::size_t>(p)]) << p;
    // Out of range clamps; no layers at all leave the base alone.
    EXPECT_EQ(peeledStates(base, layers, present, -3), byPosition[0]);
    EXPECT_EQ(peeledStates(base, layers, present, 99), byPosition[6]);
    EXPECT_EQ(peeledStates(base, {}, {}, 4), base);
}

TEST(Peeling, ThePhantomPeelsSkinFatMusclesSkeletonThenOrgans)
{
    const PhantomData phantom = generatePhantom(8.0);
    const Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    const std::vector<PeelLayer> layers = peelLayers(scene, phantom.anatomy);
    EXPECT_EQ(presentLayers(layers), (std::vector<PeelLayer>{PeelLayer::Skin, PeelLayer::Fat, PeelLayer::Muscle,
                                                             PeelLayer::Skeleton, PeelLayer::Organs}));
    const auto layerOf = [&](const char* caption) {
        for (std::size_t s = 1; s < scene.segments.size(); ++s) {
            const AnatomyLabel* l = phantom.anatomy.findLabel(scene.segments[s].labelValue);
            if (l && l->defaultCaption() == caption)
                return layers[s];
        }
        ADD_FAILURE() << "no " << caption;
        return PeelLayer::Organs;
    };
    EXPECT_EQ(layerOf("Skin"), PeelLayer::Skin);
    EXPECT_EQ(layerOf("Subcutaneous fat"), PeelLayer::Fat);
    EXPECT_EQ(layerOf("Back muscles"), PeelLayer::Muscle);
    EXPECT_EQ(layerOf("Sternum"), PeelLayer::Skeleton);
    EXPECT_EQ(layerOf("Liver"), PeelLayer::Organs);
    EXPECT_EQ(layerOf("Heart"), PeelLayer::Organs);
}
