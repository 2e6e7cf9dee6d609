// The torso's soft tissue painters and their CT values: body wall, lungs and diaphragm, abdominal
// organs and bowel, heart, great vessels, airways and thyroid.
#include "core/phantom/PhantomTorso.hpp"

#include <algorithm>
#include <cmath>

namespace ves::phantom {

namespace {

auto walled(float wallMm, float wallHu, float innerHu, float halfBlendMm)
{
    return [=](const Vec3&, float d) { return shellHu(d, wallMm, wallHu, innerHu, halfBlendMm); };
}

bool inEllipse(float x, float y, float a, float b)
{
    return (x / a) * (x / a) + (y / b) * (y / b) < 1.0f;
}

} // namespace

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

} // namespace ves::phantom
