#pragma once
// The procedural torso's parts shared by its source files (internal to ves_core): the label
// values, the tissue HU values, the per-slice outline shapes (PhantomGeometry.cpp), the tube model
// (PhantomModel.cpp) and the painters of the soft tissue (PhantomSoftTissue.cpp) and the skeleton
// (PhantomSkeleton.cpp). Phantom.cpp assembles them; its top comment describes the method.
#include <cstdint>
#include <vector>

#include "core/phantom/PhantomShapes.hpp"

namespace ves::phantom {

// Raw label values; they are the <id>s of anatomy/phantom.xml.
// clang-format off
enum Label : std::uint8_t {
    Background = 0, Skin, SubcutaneousFat, ChestWallMuscles, AbdominalWallMuscles, BackMuscles, GlutealMuscles,
    PsoasMajor, Diaphragm, ThoracicVertebrae, LumbarVertebrae, SacrumCoccyx, IntervertebralDiscs, RibsRight,
    RibsLeft, CostalCartilages, Sternum, ClavicleRight, ClavicleLeft, ScapulaRight, ScapulaLeft, HipBoneRight,
    HipBoneLeft, FemurRight, FemurLeft, LungRight, LungLeft, TracheaBronchi, Heart, Pericardium, Aorta,
    IliacArteries, PulmonaryArteries, SuperiorVenaCava, InferiorVenaCava, Spleen, Oesophagus, Stomach, Liver,
    Gallbladder, Pancreas, SmallIntestine, Colon, Rectum, KidneyRight, KidneyLeft, Ureters, UrinaryBladder,
    ThyroidGland, AdrenalGlands, SpinalCord
};
// clang-format on

// Tissue values in Hounsfield units (contrast-enhanced blood, as in a venous-arterial phase CT).
namespace hu {
constexpr float air = -1000, lung = -860, fat = -100, visceralFat = -90, fluid = 8, skin = 40, muscle = 50, soft = 40,
                liver = 62, spleen = 50, kidneyCortex = 120, kidneyMedulla = 35, arterialBlood = 170, venousBlood = 110,
                heartBlood = 150, myocardium = 45, cartilage = 130, disc = 85, cortical = 750;
} // namespace hu

constexpr float kSkinMm = 2.5f;
constexpr float kRibRadiusMm = 5.0f;
constexpr float kRibClearanceMm = kRibRadiusMm + 3.0f; // rib centre line to the lung surface
constexpr float kDegree = kPi / 180.0f;

// Outline curves along z (PhantomGeometry.cpp): the ellipse through the rib centre lines...
extern const Curve cageHalfWidth;
extern const Curve cageHalfDepth;
extern const Curve cageCentreY;
// ...the centre of the vertebral bodies (kyphosis, lordosis, sacral curve) and the sternum.
extern const Curve spineY;
extern const Curve sternumHalfWidth;
extern const Curve sternumHalfDepth;

float vertebralHalfWidth(float z);
float vertebralHalfDepth(float z);
float canalRadius(float z);
float canalCentreY(float z);
float sternumY(float z);

// Everything the per-voxel shapes need about one axial slice.
struct Slice {
    float zMm = 0;
    float bodyA = 1, bodyB = 1, bodyCy = 0; // superellipse half width, half depth, centre y
    float cageA = 1, cageB = 1, cageCy = 0;
    float spineYMm = 0;
    float thorax = 0;        // 1 in the chest, 0 in the abdomen and pelvis
    float mediastinumMm = 0; // half width of the mediastinum between the lungs
};

Slice sliceAt(float z);

float bodySdf(const Vec3& p, const Slice& s);
float cageSdf(const Vec3& p, const Slice& s);
// The paravertebral groove behind the ribs' necks that holds the deep back muscles.
float grooveSdf(const Vec3& p, const Slice& s);
// Subcutaneous fat and muscle wall thickness (mm) at normalized outline position u (x), v (y).
float fatMm(float u, float v, float z);
float muscleMm(float u, float v, float z);
// Inner surface of the trunk wall: negative inside the thoracic and abdominal cavities.
float cavitySdf(const Vec3& p, const Slice& s);
// Diaphragm: two domes (right higher) blended; the distance above its upper surface in mm.
float aboveDiaphragm(const Vec3& p);

using Canvas = SlabCanvas<Slice>;

const auto noClip = [](const Vec3&, const Slice&) { return -1e30f; };
inline auto flat(float valueHu)
{
    return [valueHu](const Vec3&, float) { return valueHu; };
}

// Tubes and other geometry shared by all threads (independent of the voxel size).
struct Model {
    std::vector<Tube> ribsRight, ribsLeft, cartilages, clavicleRight, clavicleLeft, oesophagus, stomach, smallIntestine,
        colon, rectum, pancreas, psoas, ureters, aorta, iliacArteries, pulmonaryArteries, superiorVenaCava,
        inferiorVenaCava, airways, spinalCanal, spinalCord;
    std::vector<float> vertebraZ; // body centres T1..T12, L1..L5
};

Model buildModel();

// The painters, in the order Phantom.cpp applies them (later structures win).
// Skin, subcutaneous fat, the muscle wall and the (unlabelled) fat of the body cavities.
void paintBodyWall(Canvas& c);
void paintThorax(Canvas& c, const Model& m);
void paintAbdomen(Canvas& c, const Model& m);
void paintHeartAndVessels(Canvas& c, const Model& m);
void paintSkeleton(Canvas& c, const Model& m);

} // namespace ves::phantom
