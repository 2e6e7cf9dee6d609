// The torso's outline along z (body, rib cage, spine, sternum) and the per-slice shapes built on
// it: body surface, rib cage, paravertebral groove, trunk wall, cavities and diaphragm.
#include "core/phantom/PhantomTorso.hpp"

#include <algorithm>
#include <cmath>

namespace ves::phantom {

namespace {

// Torso outline (a superellipse per axial slice): half width and front / back extent in mm.
const Curve bodyHalfWidth{{-240, 160}, {-190, 165}, {-130, 155}, {-60, 148}, {0, 155},
                          {60, 163},   {130, 166},  {190, 170},  {215, 165}, {240, 125}};
const Curve bodyFront{{-240, 100}, {-190, 105}, {-130, 100}, {-60, 108}, {0, 110},
                      {60, 112},   {130, 110},  {190, 100},  {215, 90},  {240, 70}};
const Curve bodyBack{{-240, 115}, {-190, 118}, {-130, 105}, {-60, 100}, {0, 105},
                     {60, 118},   {130, 125},  {190, 122},  {215, 112}, {240, 85}};

} // namespace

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

} // namespace ves::phantom
