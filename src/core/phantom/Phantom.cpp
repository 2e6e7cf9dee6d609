#include "core/phantom/Phantom.hpp"

// The procedural torso (feature D3). Every structure is an implicit shape (signed distance in mm)
// painted in a fixed order onto a grid that starts as air: a voxel takes the label of the last
// structure that covers its centre, and its HU value is blended towards the structure's HU by the
// fraction of the voxel the structure covers (a smoothstep over one voxel), which gives
// partial-volume edges. World space is RAS: +x patient's right, +y anterior, +z superior; the body
// is centred on the origin, from the pelvis (z = -240) to the base of the neck (z = +240).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "core/Error.hpp"
#include "core/Resources.hpp"
#include "core/phantom/PhantomShapes.hpp"

namespace ves {
namespace {

using namespace phantom;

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

constexpr float kExtentMm[3] = {360.0f, 260.0f, 480.0f}; // grid size along x, y, z
constexpr float kSkinMm = 2.5f;
constexpr float kRibRadiusMm = 5.0f;
constexpr float kRibClearanceMm = kRibRadiusMm + 3.0f; // rib centre line to the lung surface
constexpr float kNoiseSigmaHu = 10.0f;
constexpr float kDegree = kPi / 180.0f;

// Torso outline (a superellipse per axial slice): half width and front / back extent in mm.
const Curve bodyHalfWidth{{-240, 160}, {-190, 165}, {-130, 155}, {-60, 148}, {0, 155},
                          {60, 163},   {130, 166},  {190, 170},  {215, 165}, {240, 125}};
const Curve bodyFront{{-240, 100}, {-190, 105}, {-130, 100}, {-60, 108}, {0, 110},
                      {60, 112},   {130, 110},  {190, 100},  {215, 90},  {240, 70}};
const Curve bodyBack{{-240, 115}, {-190, 118}, {-130, 105}, {-60, 100}, {0, 105},
                     {60, 118},   {130, 125},  {190, 122},  {215, 112}, {240, 85}};
// Rib cage: the ellipse through the rib centre lines.
const Curve cageHalfWidth{{-50, 112}, {-20, 120}, {20, 128}, {70, 134}, {125, 130}, {175, 110}, {215, 82}, {240, 45}};
const Curve cageHalfDepth{{-50, 82}, {-20, 86}, {20, 90}, {70, 91}, {125, 88}, {175, 80}, {215, 68}, {240, 52}};
const Curve cageCentreY{{-50, 2}, {70, 2}, {125, 0}, {175, -4}, {215, -12}, {240, -22}};
// Centre of the vertebral bodies (kyphosis, lordosis, sacral curve).
const Curve spineY{{-238, -72}, {-180, -50}, {-140, -34}, {-100, -25}, {-40, -27},
                   {20, -36},   {90, -45},   {170, -46},  {245, -45}};
const Curve sternumHalfWidth{{20, 5}, {40, 10}, {55, 16}, {150, 19}, {165, 21}, {178, 25}, {198, 27}};
const Curve sternumHalfDepth{{20, 3.5f}, {45, 5.5f}, {160, 6}, {175, 7.5f}, {198, 8}};

float vertebralHalfWidth(float z)
{
    return mix(24.0f, 16.0f + 6.0f * (228.0f - z) / 228.0f, smoothstep(-8, 4, z));
}
float vertebralHalfDepth(float z)
{
    return mix(18.0f, 13.0f + 4.0f * (228.0f - z) / 228.0f, smoothstep(-8, 4, z));
}
float canalRadius(float z)
{
    return mix(10.0f, 8.0f, smoothstep(-10, 10, z));
}
float canalCentreY(float z)
{
    return spineY(z) - vertebralHalfDepth(z) - canalRadius(z) + 1.0f;
}
float sternumY(float z)
{
    return cageCentreY(z) + cageHalfDepth(z) + 2.0f;
}

// Everything the per-voxel shapes need about one axial slice.
struct Slice {
    float zMm = 0;
    float bodyA = 1, bodyB = 1, bodyCy = 0; // superellipse half width, half depth, centre y
    float cageA = 1, cageB = 1, cageCy = 0;
    float spineYMm = 0;
    float thorax = 0;        // 1 in the chest, 0 in the abdomen and pelvis
    float mediastinumMm = 0; // half width of the mediastinum between the lungs
};

Slice sliceAt(float z)
{
    Slice s;
    s.zMm = z;
    s.bodyA = bodyHalfWidth(z);
    s.bodyB = 0.5f * (bodyFront(z) + bodyBack(z));
    s.bodyCy = 0.5f * (bodyFront(z) - bodyBack(z));
    s.cageA = cageHalfWidth(z);
    s.cageB = cageHalfDepth(z);
    s.cageCy = cageCentreY(z);
    s.spineYMm = spineY(z);
    s.thorax = smoothstep(-50, 0, z);
    s.mediastinumMm = 8.0f + 8.0f * smoothstep(110, 140, z);
    return s;
}

float bodySdf(const Vec3& p, const Slice& s)
{
    return superellipseSdf(p.x, p.y - s.bodyCy, s.bodyA, s.bodyB);
}
float cageSdf(const Vec3& p, const Slice& s)
{
    return ellipseSdf({p.x, p.y - s.cageCy}, {s.cageA, s.cageB});
}
// The paravertebral groove behind the ribs' necks that holds the deep back muscles.
float grooveSdf(const Vec3& p, const Slice& s)
{
    return ellipseSdf({p.x, p.y - (s.spineYMm - 62.0f)}, {42, 50});
}

// Subcutaneous fat and muscle wall thickness (mm) at normalized outline position u (x), v (y).
float fatMm(float u, float v, float z)
{
    const float abdomen = smoothstep(30, -20, z), pelvis = smoothstep(-140, -190, z);
    const float front = std::max(v, 0.0f), back = std::max(-v, 0.0f);
    return 10.0f + abdomen * (4.0f + 14.0f * front * front + 5.0f * u * u * u * u) + pelvis * 10.0f * back;
}

float muscleMm(float u, float v, float z)
{
    const float paraspinal = 40.0f * std::exp(-(u * u) / (0.33f * 0.33f)) * smoothstep(-0.2f, -0.7f, v);
    const float pelvis = smoothstep(-150, -200, z);
    return 12.0f + 4.0f * u * u + paraspinal + pelvis * (30.0f * std::max(-v, 0.0f) + 10.0f * u * u);
}

// Inner surface of the trunk wall: negative inside the thoracic and abdominal cavities.
float cavitySdf(const Vec3& p, const Slice& s)
{
    const float dBody = bodySdf(p, s);
    const float u = p.x / s.bodyA, v = (p.y - s.bodyCy) / s.bodyB;
    const float abdominal = dBody + kSkinMm + fatMm(u, v, s.zMm) + muscleMm(u, v, s.zMm);
    const float thoracic = std::max(cageSdf(p, s) + kRibClearanceMm, -grooveSdf(p, s));
    return mix(abdominal, thoracic, s.thorax);
}

// Diaphragm: two domes (right higher) blended; the distance above its upper surface in mm.
float aboveDiaphragm(const Vec3& p)
{
    const float k = 80.0f, sx = 115.0f * 115.0f, sy = 122.0f * 122.0f, dy = p.y - 9.0f;
    const float xr = p.x - 65.0f, xl = p.x + 65.0f;
    const float zr = 66.0f - k * (xr * xr / sx + dy * dy / sy), zl = 56.0f - k * (xl * xl / sx + dy * dy / sy);
    const Vec2 gr(-2.0f * k * xr / sx, -2.0f * k * dy / sy), gl(-2.0f * k * xl / sx, -2.0f * k * dy / sy);
    const float blend = 20.0f, h = std::clamp(0.5f + 0.5f * (zr - zl) / blend, 0.0f, 1.0f);
    const float zTop = mix(zl, zr, h) + blend * h * (1.0f - h);
    const Vec2 g = gl + (gr - gl) * h;
    return (p.z - zTop) / std::sqrt(1.0f + glm::dot(g, g));
}

Tube tube(std::initializer_list<TubeNode> nodes, float bulge = 0.0f, float bulgePeriodMm = 1.0f)
{
    return Tube{nodes, bulge, bulgePeriodMm};
}

Tube mirrored(Tube t)
{
    for (TubeNode& n : t.nodes)
        n.p.x = -n.p.x;
    return t;
}

using Canvas = SlabCanvas<Slice>;

const auto noClip = [](const Vec3&, const Slice&) { return -1e30f; };
auto flat(float valueHu)
{
    return [valueHu](const Vec3&, float) { return valueHu; };
}
auto walled(float wallMm, float wallHu, float innerHu, float halfBlendMm)
{
    return [=](const Vec3&, float d) { return shellHu(d, wallMm, wallHu, innerHu, halfBlendMm); };
}
auto bone(float cortexMm, float cancellousHu, float halfBlendMm)
{
    return [=](const Vec3&, float d) { return shellHu(d, cortexMm, hu::cortical, cancellousHu, halfBlendMm); };
}

// Tubes and other geometry shared by all threads (independent of the voxel size).
struct Model {
    std::vector<Tube> ribsRight, ribsLeft, cartilages, clavicleRight, clavicleLeft, oesophagus, stomach, smallIntestine,
        colon, rectum, pancreas, psoas, ureters, aorta, iliacArteries, pulmonaryArteries, superiorVenaCava,
        inferiorVenaCava, airways, spinalCanal, spinalCord;
    std::vector<float> vertebraZ; // body centres T1..T12, L1..L5
};

Vec3 cageContour(float side, float angle, float z)
{
    return {side * cageHalfWidth(z) * std::cos(angle), cageCentreY(z) + cageHalfDepth(z) * std::sin(angle), z};
}

void buildRibs(Model& m)
{
    const float dropMm[12] = {25, 40, 50, 55, 60, 62, 65, 62, 58, 50, 30, 20};
    const float endDeg[12] = {62, 62, 62, 62, 62, 62, 62, 52, 45, 38, 5, -30};
    const float sternalZ[7] = {195, 172, 150, 130, 108, 84, 60};
    for (const float side : {1.0f, -1.0f}) {
        for (int i = 0; i < 12; ++i) {
            const float zc = m.vertebraZ[static_cast<std::size_t>(i)];
            const float ys = spineY(zc), tpY = canalCentreY(zc) - 8.0f;
            const float r = i == 0 ? 5.5f : (i >= 10 ? 4.5f : kRibRadiusMm);
            Tube rib;
            rib.nodes.push_back(
                {{side * (vertebralHalfWidth(zc) - 1.0f), ys - 0.4f * vertebralHalfDepth(zc), zc + 8}, r});
            rib.nodes.push_back({{side * 30.0f, tpY, zc + 3}, r});
            const float z0 = zc + 2.0f, a0 = -std::acos(std::min(0.9f, 44.0f / cageHalfWidth(z0))),
                        a1 = endDeg[i] * kDegree;
            for (int n = 0; n <= 16; ++n) {
                const float t = static_cast<float>(n) / 16.0f;
                rib.nodes.push_back({cageContour(side, mix(a0, a1, t), z0 - dropMm[i] * std::pow(t, 1.3f)), r});
            }
            (side > 0 ? m.ribsRight : m.ribsLeft).push_back(rib);
            if (i >= 10)
                continue; // floating ribs
            // Costal cartilage: ribs 1-7 to the sternum, 8-10 up to the cartilage above.
            const float zEnd = z0 - dropMm[i];
            const float zTo = i < 7 ? sternalZ[i] : 52.0f - 8.0f * static_cast<float>(i - 7);
            const float aTo = (i < 7 ? 84.0f : 78.0f - 4.0f * static_cast<float>(i - 7)) * kDegree;
            Tube cartilage;
            for (int n = 0; n <= 8; ++n) {
                const float t = static_cast<float>(n) / 8.0f;
                cartilage.nodes.push_back(
                    {cageContour(side, mix(a1, aTo, t), mix(zEnd, zTo, t)), i == 0 ? 6.0f : 4.5f});
            }
            m.cartilages.push_back(cartilage);
        }
    }
}

void buildSmallIntestine(Model& m)
{
    // Duodenum: a C around the pancreatic head, then across the aorta to the duodenojejunal flexure.
    Tube path = tube({{{22, 44, -48}, 11},
                      {{44, 32, -56}, 12},
                      {{60, 12, -66}, 12},
                      {{54, 10, -88}, 12},
                      {{20, 24, -98}, 12},
                      {{-12, 26, -92}, 11},
                      {{-30, 30, -76}, 11}});
    // Jejunum and ileum: four levels of loops meandering front to back, ending at the caecum.
    for (int level = 0; level < 4; ++level) {
        const float fl = static_cast<float>(level), z = -92.0f - 24.0f * fl;
        for (int n = 0; n <= 30; ++n) {
            const float t = static_cast<float>(n) / 30.0f;
            const float x = level % 2 == 0 ? mix(-58, 58, t) : mix(58, -58, t);
            path.nodes.push_back({{x, 34.0f + 18.0f * std::sin(2.0f * kPi * (x + 12.0f * fl) / 48.0f),
                                   z + 2.0f * std::sin(x / 17.0f + fl)},
                                  10.5f});
        }
    }
    // Terminal ileum: across the lower pelvis to the caecum in the right iliac fossa.
    for (const Vec3 p : {Vec3(-30, 8, -176), Vec3(20, 6, -176), Vec3(50, 10, -162), Vec3(62, 16, -150)})
        path.nodes.push_back({p, 10.5f});
    m.smallIntestine = {path};
}

Model buildModel()
{
    Model m;
    for (int i = 0; i < 12; ++i)
        m.vertebraZ.push_back(228.0f - 20.0f * static_cast<float>(i));
    for (int i = 0; i < 5; ++i)
        m.vertebraZ.push_back(-17.0f - 30.0f * static_cast<float>(i));
    buildRibs(m);
    buildSmallIntestine(m);

    const float ys = sternumY(200.0f);
    const Tube clavicle = tube({{{18, ys + 2, 201}, 7.5f},
                                {{48, ys + 14, 207}, 7},
                                {{82, ys + 8, 214}, 6.5f},
                                {{112, ys - 15, 220}, 6.5f},
                                {{134, ys - 45, 224}, 7.5f}});
    m.clavicleRight = {clavicle};
    m.clavicleLeft = {mirrored(clavicle)};

    m.oesophagus = {tube({{{-3, -22, 250}, 8},
                          {{-4, -24, 200}, 8},
                          {{-2, -26, 160}, 7.5f},
                          {{2, -26, 110}, 8},
                          {{0, -22, 60}, 8},
                          {{-12, 0, 38}, 8},
                          {{-35, -5, 28}, 8.5f},
                          {{-50, -10, 27}, 9}})};
    m.stomach = {tube({{{-70, -25, 42}, 28},
                       {{-78, 0, 15}, 33},
                       {{-68, 22, -20}, 30},
                       {{-28, 50, -38}, 19},
                       {{2, 50, -42}, 13},
                       {{22, 44, -48}, 11}})};
    m.colon = {tube({{{82, 12, -152}, 24},
                     {{88, 4, -125}, 22},
                     {{92, 0, -95}, 20},
                     {{88, 8, -72}, 19},
                     {{72, 30, -66}, 18},
                     {{38, 50, -78}, 17},
                     {{0, 52, -85}, 16},
                     {{-36, 48, -78}, 16},
                     {{-66, 32, -58}, 16},
                     {{-85, 15, -30}, 16},
                     {{-98, -8, -55}, 15},
                     {{-100, -12, -95}, 15},
                     {{-95, -6, -130}, 15},
                     {{-74, 14, -150}, 14},
                     {{-40, 28, -162}, 13},
                     {{-12, 12, -160}, 13},
                     {{2, -12, -168}, 14}},
                    0.12f, 26.0f)};
    m.rectum = {tube(
        {{{2, -12, -168}, 14}, {{0, -18, -190}, 18}, {{0, -16, -215}, 17}, {{0, -6, -238}, 12}, {{0, 5, -255}, 9}})};
    m.pancreas = {tube({{{40, 5, -50}, 15},
                        {{22, 22, -42}, 12},
                        {{-5, 26, -36}, 11},
                        {{-35, 18, -30}, 10},
                        {{-62, 0, -24}, 9},
                        {{-82, -18, -16}, 8}})};
    const Tube psoas = tube({{{30, -28, -10}, 8},
                             {{36, -24, -40}, 13},
                             {{42, -18, -75}, 18},
                             {{50, -10, -110}, 21},
                             {{60, 0, -140}, 20},
                             {{72, 12, -170}, 16},
                             {{78, 32, -200}, 15},
                             {{80, 50, -230}, 13},
                             {{82, 58, -250}, 12}});
    m.psoas = {psoas, mirrored(psoas)};
    const Tube ureter = tube({{{50, -22, -56}, 3.5f},
                              {{44, -14, -80}, 3.5f},
                              {{40, -10, -112}, 3.5f},
                              {{46, -6, -148}, 3.5f},
                              {{52, -8, -178}, 3.5f},
                              {{42, 4, -198}, 3.5f},
                              {{22, 18, -212}, 3.5f}});
    Tube leftUreter = mirrored(ureter);
    leftUreter.nodes.front().p = {-50, -20, -42};
    m.ureters = {ureter, leftUreter};

    m.aorta = {tube({{{0, 15, 100}, 13},
                     {{8, 18, 128}, 15},
                     {{6, 20, 152}, 14},
                     {{-12, 10, 171}, 13},
                     {{-28, -10, 168}, 12},
                     {{-30, -28, 155}, 11},
                     {{-30, -31, 138}, 11},
                     {{-28, -30, 90}, 11},
                     {{-22, -24, 40}, 10.5f},
                     {{-14, -14, 0}, 10},
                     {{-10, 2, -40}, 10},
                     {{-8, 7, -70}, 9.5f},
                     {{-8, 9, -100}, 9}})};
    m.iliacArteries = {tube({{{-8, 9, -100}, 8},
                             {{18, 4, -122}, 7},
                             {{40, 0, -145}, 6.5f},
                             {{52, 14, -175}, 6},
                             {{64, 38, -208}, 6},
                             {{68, 54, -240}, 6},
                             {{69, 58, -250}, 6}}),
                       tube({{{-8, 9, -100}, 8},
                             {{-32, 4, -122}, 7},
                             {{-48, 0, -145}, 6.5f},
                             {{-58, 14, -175}, 6},
                             {{-66, 38, -208}, 6},
                             {{-70, 54, -240}, 6},
                             {{-71, 58, -250}, 6}})};
    m.pulmonaryArteries = {tube({{{-12, 42, 100}, 13}, {{-18, 32, 122}, 13}, {{-15, 12, 136}, 12}}),
                           tube({{{-15, 12, 136}, 11}, {{5, -2, 128}, 10}, {{30, -8, 118}, 9.5f}, {{55, -12, 112}, 8}}),
                           tube({{{55, -12, 112}, 6}, {{72, -5, 165}, 5}, {{76, 0, 195}, 3.5f}}),
                           tube({{{55, -12, 112}, 6}, {{82, 32, 98}, 5}, {{98, 50, 82}, 3.5f}}),
                           tube({{{55, -12, 112}, 7}, {{70, -32, 78}, 5.5f}, {{82, -55, 35}, 4}}),
                           tube({{{-15, 12, 136}, 11}, {{-35, -2, 145}, 10}, {{-55, -12, 138}, 8}}),
                           tube({{{-55, -12, 138}, 6}, {{-70, -5, 180}, 5}, {{-72, 5, 208}, 3.5f}}),
                           tube({{{-55, -12, 138}, 5.5f}, {{-82, 25, 108}, 4.5f}, {{-96, 40, 92}, 3.5f}}),
                           tube({{{-55, -12, 138}, 7}, {{-70, -35, 85}, 5.5f}, {{-82, -56, 40}, 4}})};
    m.superiorVenaCava = {tube({{{30, 6, 212}, 10}, {{31, 10, 170}, 11}, {{31, 12, 125}, 11}, {{28, 8, 100}, 11}}),
                          tube({{{-60, 8, 214}, 7}, {{-25, 20, 213}, 8}, {{5, 20, 212}, 9}, {{30, 6, 212}, 10}}),
                          tube({{{55, -2, 245}, 8}, {{40, 2, 225}, 9}, {{30, 6, 212}, 10}})};
    m.inferiorVenaCava = {tube({{{20, 2, -105}, 11},
                                {{22, 0, -60}, 12},
                                {{24, -4, -20}, 13},
                                {{25, -6, 15}, 14},
                                {{27, -4, 45}, 14},
                                {{22, 2, 70}, 13}})};
    m.airways = {tube({{{0, 0, 250}, 9.5f}, {{0, -4, 200}, 9.5f}, {{0, -12, 148}, 9}}),
                 tube({{{0, -12, 148}, 8}, {{22, -18, 138}, 7}, {{42, -24, 126}, 6.5f}}),
                 tube({{{42, -24, 126}, 5}, {{62, -20, 158}, 4}, {{70, -14, 185}, 3}}),
                 tube({{{42, -24, 126}, 6}, {{52, -28, 105}, 5.5f}}),
                 tube({{{52, -28, 105}, 4.5f}, {{72, 10, 95}, 3.5f}}),
                 tube({{{52, -28, 105}, 5}, {{68, -40, 70}, 4}, {{78, -50, 40}, 3}}),
                 tube({{{0, -12, 148}, 8}, {{-26, -14, 137}, 7}, {{-48, -18, 124}, 6.5f}}),
                 tube({{{-48, -18, 124}, 5}, {{-64, -14, 160}, 4}, {{-70, -6, 188}, 3}}),
                 tube({{{-48, -18, 124}, 4.5f}, {{-76, 10, 104}, 3.5f}}),
                 tube({{{-48, -18, 124}, 5.5f}, {{-66, -40, 80}, 4}, {{-78, -52, 45}, 3}})};
    Tube canal, cord;
    for (float z = 250.0f; z >= -160.0f; z -= 10.0f) {
        canal.nodes.push_back({{0, canalCentreY(z), z}, canalRadius(z) - 0.5f});
        if (z >= -20.0f)
            cord.nodes.push_back({{0, canalCentreY(z), z}, mix(2.5f, 5.0f, smoothstep(-20, 20, z))});
    }
    m.spinalCanal = {canal};
    m.spinalCord = {cord};
    return m;
}

bool inEllipse(float x, float y, float a, float b)
{
    return (x / a) * (x / a) + (y / b) * (y / b) < 1.0f;
}

// Skin, subcutaneous fat, the muscle wall and the (unlabelled) fat of the body cavities.
void paintBodyWall(Canvas& c)
{
    const float hw = c.halfBlendMm();
    c.forEachVoxel(c.slabBox(), [&](std::size_t idx, const Vec3& p, const Slice& s) {
        const float dBody = bodySdf(p, s);
        if (dBody >= hw)
            return;
        const float depth = -dBody, u = p.x / s.bodyA, v = (p.y - s.bodyCy) / s.bodyB;
        const float fatEnd = kSkinMm + fatMm(u, v, s.zMm);
        const float groove = grooveSdf(p, s);
        const float thoracic = std::max(cageSdf(p, s) + kRibClearanceMm, -groove);
        const float cavity = mix(dBody + fatEnd + muscleMm(u, v, s.zMm), thoracic, s.thorax);
        float tissue = mix(hu::skin, hu::fat, smoothstep(kSkinMm - hw, kSkinMm + hw, depth));
        tissue = mix(tissue, hu::muscle, smoothstep(fatEnd - hw, fatEnd + hw, depth));
        tissue = mix(tissue, hu::visceralFat, coverage(cavity, hw));
        c.value(idx) = mix(hu::air, tissue, coverage(dBody, hw));
        std::uint8_t label = Background;
        if (dBody >= 0.0f)
            label = Background;
        else if (depth < kSkinMm)
            label = Skin;
        else if (cavity < 0.0f)
            label = Background;
        else if (depth < fatEnd)
            label = SubcutaneousFat;
        else if (s.thorax >= 0.5f)
            label = (groove < 0.0f || inEllipse(u, v + 1.0f, 0.45f, 0.5f)) ? BackMuscles : ChestWallMuscles;
        else if (s.zMm < -150.0f && v < 0.15f)
            label = GlutealMuscles;
        else
            label = inEllipse(u, v + 1.0f, 0.7f, 0.65f) ? BackMuscles : AbdominalWallMuscles;
        c.label(idx) = label;
    });
}

void paintThorax(Canvas& c, const Model& m)
{
    const float hw = c.halfBlendMm();
    for (const float side : {1.0f, -1.0f}) {
        const auto lungSdf = [side](const Vec3& p, const Slice& s) {
            const float medial = s.mediastinumMm + 18.0f * smoothstep(s.spineYMm + 28.0f, s.spineYMm + 8.0f, p.y);
            return std::max({cageSdf(p, s) + kRibClearanceMm, -grooveSdf(p, s), -aboveDiaphragm(p), medial - side * p.x,
                             ellipsoidSdf(p - Vec3(side * 45.0f, -5.0f, 140.0f), {118, 100, 95})});
        };
        const auto lungHu = [](const Vec3& p, float) {
            // Denser in the dependent (posterior) parts, with a faint vascular texture.
            return hu::lung + 35.0f * std::clamp(-p.y / 90.0f, -1.0f, 1.0f) +
                   15.0f * std::sin(0.21f * p.x) * std::sin(0.17f * p.y + 1.0f) * std::sin(0.19f * p.z + 2.0f);
        };
        c.paint(side > 0 ? LungRight : LungLeft, Box::around({side * 80.0f, 0, 115}, {75, 105, 125}), lungSdf, lungHu);
    }
    c.paint(
        Diaphragm, Box::around({0, 0, 15}, {155, 110, 62}),
        [](const Vec3& p, const Slice& s) {
            return std::max(std::abs(aboveDiaphragm(p) + 3.0f) - 3.0f, cavitySdf(p, s));
        },
        flat(hu::muscle));
    c.paintTubes(Oesophagus, m.oesophagus, noClip, walled(5.5f, hu::soft, -700.0f, hw));
}

void paintAbdomen(Canvas& c, const Model& m)
{
    const float hw = c.halfBlendMm();
    const auto inAbdomen = [](const Vec3& p, const Slice& s) {
        return std::max(cavitySdf(p, s) + 1.0f, aboveDiaphragm(p) + 6.0f);
    };
    const auto inCavity = [](const Vec3& p, const Slice& s) { return cavitySdf(p, s) + 1.0f; };
    // Stomach: in a supine patient the swallowed air collects in the anterior (upper) part.
    c.paintTubes(Stomach, m.stomach, inAbdomen, [hw](const Vec3& p, float d) {
        return shellHu(d, 4.0f, hu::soft, mix(20.0f, hu::air, smoothstep(32, 36, p.y)), hw);
    });
    const Frame spleen = frameAlong({-98, -38, -5}, {-0.2f, 0.75f, -0.63f}, {0, 1, 0});
    c.paint(
        Spleen, Box::around(spleen.origin, Vec3(50)),
        [&](const Vec3& p, const Slice& s) {
            return std::max(ellipsoidSdf(spleen.local(p), {24, 38, 48}), inAbdomen(p, s));
        },
        flat(hu::spleen));
    c.paint(
        Liver, Box::around({60, 5, 0}, {102, 95, 75}),
        [&](const Vec3& p, const Slice& s) {
            const float lowerSurface = (-55.0f + 0.3f * (150.0f - p.x) - p.z) / 1.044f;
            const float leftLobe = (-30.0f - p.y) - 2.0f * std::max(p.x, 0.0f);
            return std::max({ellipsoidSdf(p - Vec3(60, 5, 5), {100, 92, 72}), lowerSurface, leftLobe, inAbdomen(p, s)});
        },
        flat(hu::liver));
    c.paintTubes(SmallIntestine, m.smallIntestine, inCavity, walled(3.0f, 45.0f, 20.0f, hw));
    const auto bowelContent = [hw](float gasHu, float stoolHu) {
        return [=](const Vec3& p, float d) {
            const float mottle = smoothstep(
                0.1f, 0.5f, std::sin(0.21f * p.x + 1.0f) * std::sin(0.19f * p.y) * std::sin(0.23f * p.z + 2.0f));
            return shellHu(d, 3.0f, hu::soft, mix(gasHu, stoolHu, mottle), hw);
        };
    };
    c.paintTubes(Colon, m.colon, inCavity, bowelContent(-950.0f, -150.0f));
    c.paintTubes(Rectum, m.rectum, noClip, bowelContent(-400.0f, -60.0f));
    const Frame gallbladder = frameAlong({55, 30, -30}, {0.1f, 0.55f, -0.83f}, {0, 1, 0});
    c.paint(
        Gallbladder, Box::around(gallbladder.origin, Vec3(32)),
        [&](const Vec3& p, const Slice&) {
            return ellipsoidSdf(gallbladder.local(p), {14, 14, 28});
        },
        walled(2.0f, hu::soft, 10.0f, hw));
    c.paintTubes(Pancreas, m.pancreas, noClip, flat(45.0f));
    c.paintTubes(PsoasMajor, m.psoas, noClip, flat(hu::muscle));
    for (const float side : {1.0f, -1.0f}) {
        // Kidneys: upper pole medial, hilum facing anteromedially, cortex brighter than medulla.
        const Frame kidney = frameAlongX({side * 72.0f, side > 0 ? -38.0f : -36.0f, side > 0 ? -52.0f : -38.0f},
                                         {-side * 0.2f, -0.1f, 1.0f}, {side * 0.866f, -0.5f, 0.0f});
        c.paint(
            side > 0 ? KidneyRight : KidneyLeft, Box::around(kidney.origin, Vec3(58)),
            [&](const Vec3& p, const Slice&) {
                const Vec3 q = kidney.local(p);
                return std::max(ellipsoidSdf(q, {30, 20, 52}), 14.0f - glm::length(q - Vec3(-30, 0, 0)));
            },
            walled(7.0f, hu::kidneyCortex, hu::kidneyMedulla, hw));
        const Vec3 adrenal(side * (side > 0 ? 48.0f : 50.0f), side > 0 ? -28.0f : -30.0f, side > 0 ? 8.0f : 18.0f);
        c.paint(
            AdrenalGlands, Box::around(adrenal, {8, 16, 18}),
            [adrenal](const Vec3& p, const Slice&) {
                return ellipsoidSdf(p - adrenal, {6, 14, 16});
            },
            flat(30.0f));
    }
    c.paint(
        UrinaryBladder, Box::around({0, 38, -205}, {44, 32, 27}),
        [&](const Vec3& p, const Slice& s) {
            return std::max(ellipsoidSdf(p - Vec3(0, 38, -205), {42, 30, 25}), inCavity(p, s));
        },
        walled(3.0f, hu::soft, hu::fluid, hw));
    c.paintTubes(Ureters, m.ureters, noClip, flat(25.0f));
}

void paintHeartAndVessels(Canvas& c, const Model& m)
{
    const float hw = c.halfBlendMm();
    // Long axis from the base (right, posterior, superior) to the apex (left, anterior, inferior).
    const Frame heart = frameAlong({-25, 31, 86}, {-85, 60, -67}, {0, 1, 0});
    const Vec3 heartSemiMm(48, 40, 62);
    c.paint(
        Pericardium, Box::around(heart.origin, Vec3(75)),
        [&](const Vec3& p, const Slice&) { return ellipsoidSdf(heart.local(p), heartSemiMm + Vec3(5)); }, flat(25.0f));
    c.paint(
        Heart, Box::around(heart.origin, Vec3(70)),
        [&](const Vec3& p, const Slice&) { return ellipsoidSdf(heart.local(p), heartSemiMm); },
        [&](const Vec3& p, float d) {
            // Four chambers: the septum (local y) and the atrioventricular plane (local z) are muscle.
            const Vec3 q = heart.local(p);
            const float blood = smoothstep(8.0f - hw, 8.0f + hw, -d) *
                                smoothstep(4.0f - hw, 4.0f + hw, std::abs(q.y - 6.0f)) *
                                smoothstep(3.5f - hw, 3.5f + hw, std::abs(q.z + 22.0f));
            return mix(hu::myocardium, hu::heartBlood, blood);
        });
    c.paintTubes(PulmonaryArteries, m.pulmonaryArteries, noClip, flat(hu::arterialBlood));
    c.paintTubes(Aorta, m.aorta, noClip, flat(hu::arterialBlood));
    c.paintTubes(IliacArteries, m.iliacArteries, noClip, flat(hu::arterialBlood));
    c.paintTubes(InferiorVenaCava, m.inferiorVenaCava, noClip, flat(hu::venousBlood));
    c.paintTubes(SuperiorVenaCava, m.superiorVenaCava, noClip, flat(200.0f)); // contrast arrives from the arm
    c.paintTubes(TracheaBronchi, m.airways, noClip, walled(2.0f, 60.0f, hu::air, hw));
    for (const float side : {1.0f, -1.0f}) {
        const Vec3 lobe(side * 21.0f, 4.0f, 228.0f);
        c.paint(
            ThyroidGland, Box::around(lobe, {10, 12, 22}),
            [lobe](const Vec3& p, const Slice&) {
                return ellipsoidSdf(p - lobe, {8, 10, 20});
            },
            flat(90.0f));
    }
    c.paint(
        ThyroidGland, Box::around({0, 13, 222}, {16, 6, 8}),
        [](const Vec3& p, const Slice&) {
            return ellipsoidSdf(p - Vec3(0, 13, 222), {14, 4.5f, 6});
        },
        flat(90.0f));
}

void paintSpine(Canvas& c, const Model& m)
{
    const float hw = c.halfBlendMm();
    c.paintTubes(Background, m.spinalCanal, noClip, flat(hu::fluid)); // cerebrospinal fluid
    const std::size_t count = m.vertebraZ.size();
    const auto halfHeight = [&](std::size_t i) { return i < 12 ? 8.0f : 11.0f; };
    // Discs between the end plates (one above T1 and one above the sacrum), then the vertebrae.
    for (std::size_t i = 0; i <= count; ++i) {
        const float top = i == 0 ? 248.0f : m.vertebraZ[i - 1] - halfHeight(i - 1);
        const float bottom = i == count ? -156.0f : m.vertebraZ[i] + halfHeight(i);
        const float z = 0.5f * (top + bottom), ys = spineY(z);
        const Vec2 semi(0.98f * vertebralHalfWidth(z), 0.98f * vertebralHalfDepth(z));
        const float half = 0.5f * (top - bottom) + 1.0f;
        c.paint(
            IntervertebralDiscs, Box::around({0, ys, z}, {semi.x, semi.y, half}),
            [=](const Vec3& p, const Slice&) { return ellipticCylinderSdf(p - Vec3(0, ys, z), semi, half, 1.5f); },
            flat(hu::disc));
    }
    for (std::size_t i = 0; i < count; ++i) {
        const bool lumbar = i >= 12;
        const float zc = m.vertebraZ[i], ys = spineY(zc), h = halfHeight(i), canalR = canalRadius(zc);
        const Vec2 semi(vertebralHalfWidth(zc), vertebralHalfDepth(zc));
        const float canalY = -(semi.y + canalR - 1.0f), arch = lumbar ? 6.0f : 5.0f;
        const float spinousLen = lumbar ? 20.0f : 24.0f, spinousDrop = lumbar ? 4.0f : 14.0f;
        const float transverseLen = lumbar ? 40.0f : 30.0f, transverseBack = lumbar ? 4.0f : 8.0f;
        const auto sdf = [=](const Vec3& p, const Slice&) {
            const Vec3 q = p - Vec3(0, ys, zc);
            const float body = ellipticCylinderSdf(q, semi, h, 2.0f);
            const float ring =
                std::max(std::abs(glm::length(Vec2(q.x, q.y - canalY)) - (canalR + 0.5f * arch)) - 0.5f * arch,
                         std::abs(q.z) - 0.8f * h);
            const float spinous = capsuleSdf(q, {0, canalY - canalR - 0.5f * arch, 0},
                                             {0, canalY - canalR - spinousLen, -spinousDrop}, lumbar ? 5.0f : 4.0f);
            const float transverse = capsuleSdf({std::abs(q.x), q.y, q.z}, {canalR + 2.0f, canalY, 0},
                                                {transverseLen, canalY - transverseBack, 2.0f}, 4.5f);
            return std::min({body, ring, spinous, transverse});
        };
        const Box box{{-transverseLen - 6, ys + canalY - canalR - spinousLen - 6, zc - h - spinousDrop - 6},
                      {transverseLen + 6, ys + semi.y + 3, zc + h + 6}};
        c.paint(lumbar ? LumbarVertebrae : ThoracicVertebrae, box, sdf, bone(1.5f, 230.0f, hw));
    }
    c.paint(
        SacrumCoccyx, Box{{-58, -92, -240}, {58, -10, -154}},
        [](const Vec3& p, const Slice& s) {
            const float t = std::clamp((p.z + 238.0f) / 82.0f, 0.0f, 1.0f);
            const Vec2 semi(12.0f + 42.0f * std::pow(t, 0.7f), 7.0f + 11.0f * t);
            return std::max({ellipseSdf({p.x, p.y - s.spineYMm - 2.0f}, semi), p.z + 156.0f, -238.0f - p.z});
        },
        bone(1.5f, 220.0f, hw));
}

void paintSkeleton(Canvas& c, const Model& m)
{
    const float hw = c.halfBlendMm();
    paintSpine(c, m);
    c.paintTubes(RibsRight, m.ribsRight, noClip, bone(1.5f, 260.0f, hw));
    c.paintTubes(RibsLeft, m.ribsLeft, noClip, bone(1.5f, 260.0f, hw));
    c.paintTubes(CostalCartilages, m.cartilages, noClip, flat(hu::cartilage));
    c.paint(
        Sternum, Box{{-30, 30, 18}, {30, 110, 200}},
        [](const Vec3& p, const Slice& s) {
            const float yc = s.cageCy + s.cageB + 2.0f;
            const Vec2 semi(sternumHalfWidth(p.z), sternumHalfDepth(p.z));
            return std::max({ellipseSdf({p.x, p.y - yc}, semi), p.z - 198.0f, 20.0f - p.z});
        },
        bone(1.5f, 220.0f, hw));
    c.paintTubes(ClavicleRight, m.clavicleRight, noClip, bone(1.5f, 250.0f, hw));
    c.paintTubes(ClavicleLeft, m.clavicleLeft, noClip, bone(1.5f, 250.0f, hw));
    for (const float side : {1.0f, -1.0f}) {
        const auto mirror = [side](const Vec3& p) { return Vec3(side * p.x, p.y, p.z); };
        // Scapula: a triangular plate on the back of the rib cage, with its spine ending in the acromion.
        const Vec3 a = mirror({48, -76, 212}), b = mirror({72, -98, 112}), cc = mirror({126, -52, 204});
        const Vec3 s0 = mirror({55, -86, 186}), s1 = mirror({108, -74, 210}), s2 = mirror({132, -8, 225});
        c.paint(
            side > 0 ? ScapulaRight : ScapulaLeft,
            Box{glm::min(mirror({40, -110, 100}), mirror({142, 0, 232})),
                glm::max(mirror({40, -110, 100}), mirror({142, 0, 232}))},
            [=](const Vec3& p, const Slice&) {
                return std::min(
                    {triangleDistance(p, a, b, cc) - 3.0f, capsuleSdf(p, s0, s1, 4.5f), capsuleSdf(p, s1, s2, 5.0f)});
            },
            bone(1.5f, 300.0f, hw));
        // Hip bone (in side-local coordinates, x' = distance from the midline): iliac wing as a
        // curved plate that flares upwards, acetabulum around the femoral head, pubis and ischium.
        const Vec3 femoralHead(92, 12, -218);
        const auto hipSdf = [=](const Vec3& p, const Slice&) {
            const Vec3 q(side * p.x, p.y, p.z);
            const float t = std::clamp((q.z + 205.0f) / 93.0f, 0.0f, 1.0f), radius = 45.0f + 40.0f * t;
            const Vec2 w(q.x - 45.0f, q.y - 15.0f);
            const float a0 = -1.45f, a1 = 0.15f + 0.1f * t, angle = std::atan2(w.y, w.x);
            float arc = 0.0f;
            if (angle >= a0 && angle <= a1)
                arc = std::abs(glm::length(w) - radius);
            else
                arc = std::min(glm::length(w - radius * Vec2(std::cos(a0), std::sin(a0))),
                               glm::length(w - radius * Vec2(std::cos(a1), std::sin(a1))));
            const float f = std::clamp((angle - a0) / (a1 - a0), 0.0f, 1.0f);
            const float wing = std::max({arc - 3.5f, q.z - (-150.0f + 38.0f * std::sin(kPi * f)), -205.0f - q.z});
            const float acetabulum =
                std::max(ellipsoidSdf(q - Vec3(88, 8, -212), {24, 26, 22}), 24.5f - glm::length(q - femoralHead));
            return std::min({wing, acetabulum, capsuleSdf(q, {80, 28, -212}, {10, 66, -226}, 9.0f),
                             ellipsoidSdf(q - Vec3(9, 68, -232), {6, 10, 14}),
                             capsuleSdf(q, {8, 62, -238}, {46, 22, -252}, 8.0f),
                             capsuleSdf(q, {78, -6, -214}, {62, -22, -252}, 13.0f),
                             capsuleSdf(q, {62, -58, -158}, {50, -48, -172}, 9.0f)});
        };
        const Box hipBox{glm::min(mirror({0, -95, -252}), mirror({150, 85, -105})),
                         glm::max(mirror({0, -95, -252}), mirror({150, 85, -105}))};
        c.paint(side > 0 ? HipBoneRight : HipBoneLeft, hipBox, hipSdf, bone(2.0f, 250.0f, hw));
        const auto femurSdf = [=](const Vec3& p, const Slice&) {
            const Vec3 q(side * p.x, p.y, p.z);
            return std::min({glm::length(q - femoralHead) - 23.0f, capsuleSdf(q, femoralHead, {122, 4, -236}, 15.0f),
                             ellipsoidSdf(q - Vec3(130, -2, -232), {13, 16, 20}),
                             capsuleSdf(q, {122, 6, -236}, {116, 14, -300}, 15.0f)});
        };
        const Box femurBox{glm::min(mirror({66, -20, -255}), mirror({146, 40, -192})),
                           glm::max(mirror({66, -20, -255}), mirror({146, 40, -192}))};
        c.paint(side > 0 ? FemurRight : FemurLeft, femurBox, femurSdf, bone(2.5f, 280.0f, hw));
    }
    c.paintTubes(SpinalCord, m.spinalCord, noClip, flat(35.0f));
}

// Paints every structure, lowest priority first, then adds noise and rounds to int16 values.
void paintSlab(const Grid& grid, const std::vector<Slice>& slices, const Model& model, int k0, int k1,
               std::vector<float>& values, std::vector<std::uint8_t>& labels)
{
    Canvas canvas(grid, slices, k0, k1, values.data(), labels.data());
    paintBodyWall(canvas);
    paintThorax(canvas, model);
    paintAbdomen(canvas, model);
    paintHeartAndVessels(canvas, model);
    paintSkeleton(canvas, model);
    const std::size_t begin = canvas.index(0, 0, k0), end = canvas.index(0, 0, k1);
    for (std::size_t idx = begin; idx < end; ++idx) {
        const float noisy = values[idx] + kNoiseSigmaHu * normalNoise(idx);
        values[idx] = std::clamp(std::round(noisy), -1024.0f, 3071.0f);
    }
}

} // namespace

PhantomData generatePhantom(double voxelMm)
{
    if (std::isnan(voxelMm) || voxelMm <= 0.0)
        throw LoadError("phantom: voxel size " + std::to_string(voxelMm) + " mm is not a positive number");
    voxelMm = std::clamp(voxelMm, 0.5, 8.0);

    Grid grid;
    grid.voxelMm = static_cast<float>(voxelMm);
    int* dims[3] = {&grid.nx, &grid.ny, &grid.nz};
    for (int a = 0; a < 3; ++a) {
        *dims[a] = std::max(1, static_cast<int>(std::ceil(kExtentMm[a] / voxelMm - 1e-6)));
        grid.originMm[a] = -0.5f * static_cast<float>(*dims[a] - 1) * grid.voxelMm;
    }
    std::vector<Slice> slices;
    for (int k = 0; k < grid.nz; ++k)
        slices.push_back(sliceAt(grid.originMm.z + grid.voxelMm * static_cast<float>(k)));
    const Model model = buildModel();

    const std::size_t count =
        static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) * static_cast<std::size_t>(grid.nz);
    std::vector<float> values(count, hu::air);
    std::vector<std::uint8_t> labels(count, Background);
    // Threads over z slabs; every voxel's result is independent of the split, so the output is too.
    const int threadCount = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, std::min(8, grid.nz));
    std::vector<std::thread> threads;
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threadCount));
    for (int t = 0; t < threadCount; ++t) {
        const int k0 = grid.nz * t / threadCount, k1 = grid.nz * (t + 1) / threadCount;
        threads.emplace_back([&, t, k0, k1] {
            try {
                paintSlab(grid, slices, model, k0, k1, values, labels);
            } catch (...) {
                errors[static_cast<std::size_t>(t)] = std::current_exception();
            }
        });
    }
    for (std::thread& t : threads)
        t.join();
    for (const std::exception_ptr& e : errors)
        if (e)
            std::rethrow_exception(e);

    PhantomData data;
    data.ct.grid.dims = {grid.nx, grid.ny, grid.nz};
    data.ct.grid.voxelToWorld = glm::dmat4(1.0);
    for (int a = 0; a < 3; ++a) {
        data.ct.grid.voxelToWorld[a][a] = voxelMm;
        data.ct.grid.voxelToWorld[3][a] = -0.5 * static_cast<double>(*dims[a] - 1) * voxelMm; // centred on the origin
    }
    data.ct.sourceType = ScalarType::Int16;
    data.ct.values = std::move(values);

    std::vector<std::int64_t> raw(labels.begin(), labels.end());
    labels = {};
    data.labels = makeLabelMap(data.ct.grid, ScalarType::UInt8, raw, "phantom");

    const std::string_view xml = anatomyResource("phantom.xml");
    if (xml.empty())
        throw LoadError("phantom: anatomy/phantom.xml is not embedded in this build");
    data.anatomy = parseAnatomyXml(xml, "phantom.xml");
    reconcileAnatomyWithLabels(data.anatomy, data.labels);
    return data;
}

} // namespace ves
