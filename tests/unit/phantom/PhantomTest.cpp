// The embedded torso phantom (feature D3): determinism, its anatomy description, CT-like values,
// anatomical sides (RAS world space) and partial-volume edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/phantom/Phantom.hpp"

using namespace ves;

namespace {

// Generated once per test process; the tests only read it.
const PhantomData& phantom4mm()
{
    static const PhantomData data = generatePhantom(4.0);
    return data;
}

std::int64_t labelId(const Anatomy& anatomy, const std::string& caption)
{
    std::int64_t id = -1;
    anatomy.forEachLabel([&](const AnatomyLabel& l) {
        if (l.defaultCaption() == caption)
            id = l.id;
    });
    if (id < 0)
        ADD_FAILURE() << "no label with caption '" << caption << "'";
    return id;
}

// Voxel count, world centroid and median HU of the voxels of some labels.
struct Region {
    std::size_t count = 0;
    glm::dvec3 centroidMm{0.0};
    double medianHu = std::numeric_limits<double>::quiet_NaN();
};

Region region(const PhantomData& data, const std::vector<std::string>& captions)
{
    std::vector<bool> wanted(data.labels.segmentCount(), false);
    for (const std::string& caption : captions) {
        const int segment = data.labels.segmentOfValue(labelId(data.anatomy, caption));
        if (segment >= 0)
            wanted[static_cast<std::size_t>(segment)] = true;
    }
    Region r;
    std::vector<float> values;
    const glm::ivec3 dims = data.ct.grid.dims;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i)
                if (wanted[data.labels.at(i, j, k)]) {
                    ++r.count;
                    r.centroidMm += data.ct.grid.worldOf(glm::dvec3(i, j, k));
                    values.push_back(data.ct.at(i, j, k));
                }
    if (r.count == 0)
        return r;
    r.centroidMm /= static_cast<double>(r.count);
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    r.medianHu = values[values.size() / 2];
    return r;
}

// The body systems: the groups below the root (and any single-child wrapper groups).
const AnatomyGroup& systemsParent(const Anatomy& anatomy)
{
    const AnatomyGroup* g = &anatomy.root;
    while (g->groups.size() == 1 && g->labels.empty())
        g = &g->groups.front();
    return *g;
}

void expectGridAndLabels(double voxelMm, glm::ivec3 expectedDims)
{
    const PhantomData data = generatePhantom(voxelMm);
    EXPECT_EQ(data.ct.grid.dims, expectedDims);
    EXPECT_TRUE(data.labels.grid.sameGridAs(data.ct.grid));
    const glm::dvec3 spacing = data.ct.grid.spacingMm();
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(spacing[a], voxelMm, 1e-9);
    // Axis-aligned RAS grid centred on the origin.
    const glm::dvec3 centre = data.ct.grid.worldOf(glm::dvec3(expectedDims - 1) / 2.0);
    EXPECT_LT(glm::length(centre), 1e-6);
    EXPECT_GT(data.ct.grid.worldOf(glm::dvec3(1, 0, 0)).x, data.ct.grid.worldOf(glm::dvec3(0)).x);
    EXPECT_EQ(data.ct.sourceType, ScalarType::Int16);
    EXPECT_EQ(data.labels.sourceType, ScalarType::UInt8);
    ASSERT_EQ(data.ct.values.size(), data.ct.grid.voxelCount());

    data.anatomy.forEachLabel([&](const AnatomyLabel& l) {
        const int segment = data.labels.segmentOfValue(l.id);
        EXPECT_GE(segment, 0) << l.defaultCaption() << " (id " << l.id << ") is missing at " << voxelMm << " mm";
        if (segment >= 0) {
            EXPECT_GT(data.labels.voxelCounts[static_cast<std::size_t>(segment)], 0u);
        }
        EXPECT_FALSE(l.empty) << l.defaultCaption();
        EXPECT_FALSE(l.generated) << l.defaultCaption();
    });
    for (std::size_t s = 1; s < data.labels.segmentCount(); ++s)
        EXPECT_NE(data.anatomy.findLabel(data.labels.labelValues[s]), nullptr)
            << "label value " << data.labels.labelValues[s] << " is not described";
}

} // namespace

TEST(Phantom, IsDeterministic)
{
    const PhantomData a = generatePhantom(4.0);
    const PhantomData& b = phantom4mm();
    EXPECT_EQ(a.ct.grid.dims, b.ct.grid.dims);
    EXPECT_EQ(a.ct.grid.voxelToWorld, b.ct.grid.voxelToWorld);
    EXPECT_TRUE(a.ct.values == b.ct.values);
    EXPECT_TRUE(a.labels.segmentIndex == b.labels.segmentIndex);
    EXPECT_EQ(a.labels.labelValues, b.labels.labelValues);
}

TEST(Phantom, DescriptionHasSystemsLabelsAndTranslations)
{
    const Anatomy& anatomy = phantom4mm().anatomy;
    EXPECT_GE(anatomy.labelCount(), 25u);
    const AnatomyGroup& parent = systemsParent(anatomy);
    EXPECT_GE(parent.groups.size(), 6u);
    for (const AnatomyGroup& system : parent.groups) {
        EXPECT_FALSE(localized(system.name, "la").empty());
        EXPECT_NE(localized(system.name, "sv"), system.defaultName()) << system.defaultName();
    }
    anatomy.forEachLabel([](const AnatomyLabel& l) {
        EXPECT_TRUE(l.caption.count("la") && l.caption.count("sv")) << l.defaultCaption();
        EXPECT_FALSE(localized(l.info, "").empty()) << l.defaultCaption();
        EXPECT_TRUE(l.color.has_value()) << l.defaultCaption();
        EXPECT_GT(l.id, 0);
        EXPECT_LE(l.id, 255); // stored as uint8
    });
    const auto languages = anatomy.languages();
    EXPECT_NE(std::find(languages.begin(), languages.end(), "la"), languages.end());
    EXPECT_NE(std::find(languages.begin(), languages.end(), "sv"), languages.end());
    // UTF-8 text survives: the Swedish caption of the oesophagus.
    const AnatomyLabel* oesophagus = anatomy.findLabel(labelId(anatomy, "Oesophagus"));
    ASSERT_NE(oesophagus, nullptr);
    EXPECT_EQ(localized(oesophagus->caption, "sv"), "Matstrupe");
}

TEST(Phantom, GridAndLabelsAt4mm)
{
    expectGridAndLabels(4.0, {90, 65, 120});
}

TEST(Phantom, GridAndLabelsAt2mm)
{
    expectGridAndLabels(2.0, {180, 130, 240});
}

TEST(Phantom, VoxelSizeIsValidatedAndClamped)
{
    EXPECT_THROW(generatePhantom(0.0), LoadError);
    EXPECT_THROW(generatePhantom(-2.0), LoadError);
    EXPECT_THROW(generatePhantom(std::numeric_limits<double>::quiet_NaN()), LoadError);
    const PhantomData coarse = generatePhantom(100.0);
    EXPECT_NEAR(coarse.ct.grid.spacingMm().x, 8.0, 1e-9);
    EXPECT_EQ(coarse.ct.grid.dims, glm::ivec3(45, 33, 60));
}

TEST(Phantom, ValuesAreCtLike)
{
    const PhantomData& data = phantom4mm();
    for (const float v : data.ct.values) {
        ASSERT_EQ(v, std::round(v)) << "values are int16";
        ASSERT_GE(v, -1024.0f);
        ASSERT_LE(v, 3071.0f);
    }
    EXPECT_NEAR(data.ct.at(0, 0, 0), -1000.0f, 40.0f); // air outside the body
    EXPECT_EQ(data.labels.at(0, 0, 0), 0u);

    EXPECT_LT(region(data, {"Right lung", "Left lung"}).medianHu, -600.0);
    const Region bones = region(data, {"Thoracic vertebrae", "Lumbar vertebrae", "Sacrum and coccyx", "Right ribs",
                                       "Left ribs", "Sternum", "Right clavicle", "Left clavicle", "Right scapula",
                                       "Left scapula", "Right hip bone", "Left hip bone", "Right femur", "Left femur"});
    EXPECT_GT(bones.medianHu, 200.0);
    const Region liver = region(data, {"Liver"});
    EXPECT_GE(liver.medianHu, 40.0);
    EXPECT_LE(liver.medianHu, 80.0);
    const Region fat = region(data, {"Subcutaneous fat"});
    EXPECT_GE(fat.medianHu, -130.0);
    EXPECT_LE(fat.medianHu, -70.0);
    const Region muscle = region(data, {"Abdominal wall muscles", "Back muscles", "Psoas major"});
    EXPECT_GE(muscle.medianHu, 20.0);
    EXPECT_LE(muscle.medianHu, 80.0);
    const Region bladder = region(data, {"Urinary bladder"});
    EXPECT_GE(bladder.medianHu, -10.0);
    EXPECT_LE(bladder.medianHu, 30.0);
    EXPECT_LT(region(data, {"Trachea and bronchi"}).medianHu, -200.0);
    EXPECT_GT(region(data, {"Aorta"}).medianHu, 100.0);
}

TEST(Phantom, AnatomyIsOnTheRightSides)
{
    // RAS: +x is the patient's right, +y anterior, +z superior.
    const PhantomData& data = phantom4mm();
    const auto centroid = [&](const std::string& caption) { return region(data, {caption}).centroidMm; };
    EXPECT_GT(centroid("Liver").x, 20.0);
    EXPECT_LT(centroid("Spleen").x, -20.0);
    EXPECT_LT(centroid("Stomach").x, 0.0);
    EXPECT_LT(centroid("Heart").x, 0.0);
    EXPECT_GT(centroid("Right lung").x, 0.0);
    EXPECT_LT(centroid("Left lung").x, 0.0);
    EXPECT_GT(centroid("Right kidney").x, 0.0);
    EXPECT_LT(centroid("Left kidney").x, 0.0);
    EXPECT_GT(centroid("Inferior vena cava").x, centroid("Aorta").x);
    EXPECT_LT(centroid("Right kidney").z, centroid("Left kidney").z);
    EXPECT_GT(centroid("Right femur").x, centroid("Left femur").x);

    const glm::dvec3 spine = region(data, {"Thoracic vertebrae", "Lumbar vertebrae"}).centroidMm;
    EXPECT_LT(spine.y, centroid("Sternum").y - 50.0);
    EXPECT_LT(spine.y, centroid("Urinary bladder").y);
    EXPECT_GT(centroid("Heart").z, centroid("Liver").z);
    EXPECT_GT(centroid("Right lung").z, centroid("Diaphragm").z);

    const double bladderZ = centroid("Urinary bladder").z;
    for (const char* organ : {"Liver", "Spleen", "Stomach", "Right kidney", "Left kidney", "Heart", "Right lung",
                              "Left lung", "Pancreas", "Gallbladder", "Small intestine"})
        EXPECT_LT(bladderZ, centroid(organ).z) << organ;
}

TEST(Phantom, EdgesHavePartialVolume)
{
    // Walking in from the side along x, the first voxel that is not pure air mostly lies between
    // air and skin; with hard edges it would always be tissue.
    const PhantomData& data = phantom4mm();
    const glm::ivec3 dims = data.ct.grid.dims;
    int rows = 0, intermediate = 0;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const float v = data.ct.at(i, j, k);
                if (v <= -960.0f)
                    continue;
                ++rows;
                if (v < -200.0f)
                    ++intermediate;
                break;
            }
    ASSERT_GT(rows, 1000);
    EXPECT_GT(static_cast<double>(intermediate) / rows, 0.3);

    // Inside the body too: between the lungs (-860) and the chest wall (> 0) there are voxels of
    // intermediate value next to lung voxels.
    const int lung = data.labels.segmentOfValue(labelId(data.anatomy, "Right lung"));
    ASSERT_GE(lung, 0);
    int mixed = 0;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 1; i < dims.x; ++i)
                if (data.labels.at(i - 1, j, k) == lung && data.labels.at(i, j, k) != lung) {
                    const float v = data.ct.at(i, j, k), inside = data.ct.at(i - 1, j, k);
                    if (v > -750.0f && v < -150.0f && inside < v)
                        ++mixed;
                }
    EXPECT_GT(mixed, 50);
}
