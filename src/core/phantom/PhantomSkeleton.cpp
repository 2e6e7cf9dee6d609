// The torso's skeleton painters and their CT values: spine (vertebrae, discs, sacrum), ribs,
// cartilages, sternum, clavicles, scapulae, hip bones, femurs and the spinal cord.
#include "core/phantom/PhantomTorso.hpp"

#include <algorithm>
#include <cmath>

namespace ves::phantom {

namespace {

auto bone(float cortexMm, float cancellousHu, float halfBlendMm)
{
    return [=](const Vec3&, float d) { return shellHu(d, cortexMm, hu::cortical, cancellousHu, halfBlendMm); };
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

} // namespace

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

} // namespace ves::phantom
