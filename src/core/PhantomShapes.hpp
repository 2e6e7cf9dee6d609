#pragma once
// Implicit shapes for the procedural torso phantom (Phantom.cpp). All lengths are millimetres in
// world (RAS) space; signed distances are negative inside. Most distances are first-order
// approximations that are exact on the surface, which is all the partial-volume blend (about one
// voxel wide) needs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <glm/glm.hpp>

namespace ves::phantom {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;

inline float smoothstep(float edge0, float edge1, float x)
{
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

inline float mix(float a, float b, float t)
{
    return a + (b - a) * t;
}

// Fraction of a voxel covered by a shape at signed distance d, blended over [-halfWidth, halfWidth].
inline float coverage(float d, float halfWidthMm)
{
    return 1.0f - smoothstep(-halfWidthMm, halfWidthMm, d);
}

// Polynomial smooth maximum of a and b with blend radius k (mm).
inline float smoothMax(float a, float b, float k)
{
    const float h = std::clamp(0.5f + 0.5f * (a - b) / k, 0.0f, 1.0f);
    return mix(b, a, h) + k * h * (1.0f - h);
}

// HU of a shape with a shell (cortex, wall) of thickness shellMm around an inner value, with the
// inner boundary blended over halfWidthMm.
inline float shellHu(float d, float shellMm, float shellValueHu, float innerHu, float halfWidthMm)
{
    return mix(shellValueHu, innerHu, smoothstep(shellMm - halfWidthMm, shellMm + halfWidthMm, -d));
}

// Ellipse / ellipsoid centred at the origin with semi-axes r.
inline float ellipseSdf(Vec2 p, Vec2 r)
{
    const float k0 = glm::length(p / r);
    const float k1 = glm::length(p / (r * r));
    if (k1 < 1e-6f)
        return -std::min(r.x, r.y);
    return k0 * (k0 - 1.0f) / k1;
}

inline float ellipsoidSdf(Vec3 p, Vec3 r)
{
    const float k0 = glm::length(p / r);
    const float k1 = glm::length(p / (r * r));
    if (k1 < 1e-6f)
        return -std::min({r.x, r.y, r.z});
    return k0 * (k0 - 1.0f) / k1;
}

// Superellipse |x/a|^2.5 + |y/b|^2.5 = 1 (a rounded box, the torso cross-section), distance from
// the radial function r (homogeneous of degree 1) as (r - 1) / |grad r|.
inline float superellipseSdf(float x, float y, float a, float b)
{
    const float ax = std::abs(x) / a;
    const float by = std::abs(y) / b;
    const float px = ax * ax * std::sqrt(ax); // ax^2.5
    const float py = by * by * std::sqrt(by);
    const float s = px + py;
    if (s < 1e-9f)
        return -std::min(a, b);
    const float r = std::pow(s, 0.4f);
    // d r / d x = r^(1-n) * ax^(n-1) / a with r^(1-n) = r / s and ax^(n-1) = ax * sqrt(ax).
    const float gx = ax * std::sqrt(ax) / a;
    const float gy = by * std::sqrt(by) / b;
    const float grad = (r / s) * std::sqrt(gx * gx + gy * gy);
    return (r - 1.0f) / std::max(grad, 1e-6f);
}

// Elliptic cylinder along z (cross-section semi-axes r, half height halfHeightMm) with its edges
// rounded by roundingMm.
inline float ellipticCylinderSdf(Vec3 p, Vec2 r, float halfHeightMm, float roundingMm)
{
    const float dxy = ellipseSdf(Vec2(p.x, p.y), r - Vec2(roundingMm));
    const float dz = std::abs(p.z) - (halfHeightMm - roundingMm);
    const float outside = glm::length(Vec2(std::max(dxy, 0.0f), std::max(dz, 0.0f)));
    return std::min(std::max(dxy, dz), 0.0f) + outside - roundingMm;
}

// Distance from p to segment ab; t receives the parameter of the closest point.
inline float segmentDistance(Vec3 p, Vec3 a, Vec3 b, float& t)
{
    const Vec3 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + ab * t));
}

inline float capsuleSdf(Vec3 p, Vec3 a, Vec3 b, float radiusMm)
{
    float t = 0.0f;
    return segmentDistance(p, a, b, t) - radiusMm;
}

// Unsigned distance to the triangle abc (exact).
inline float triangleDistance(Vec3 p, Vec3 a, Vec3 b, Vec3 c)
{
    const Vec3 ba = b - a, pa = p - a, cb = c - b, pb = p - b, ac = a - c, pc = p - c;
    const Vec3 n = glm::cross(ba, ac);
    const auto sign = [](float v) { return v >= 0.0f ? 1.0f : -1.0f; };
    const bool outside = sign(glm::dot(glm::cross(ba, n), pa)) + sign(glm::dot(glm::cross(cb, n), pb)) +
                             sign(glm::dot(glm::cross(ac, n), pc)) <
                         2.0f;
    const auto edge = [](Vec3 e, Vec3 q) {
        const Vec3 v = e * std::clamp(glm::dot(e, q) / glm::dot(e, e), 0.0f, 1.0f) - q;
        return glm::dot(v, v);
    };
    const float d2 = outside ? std::min({edge(ba, pa), edge(cb, pb), edge(ac, pc)})
                             : glm::dot(n, pa) * glm::dot(n, pa) / glm::dot(n, n);
    return std::sqrt(d2);
}

// A rigid local frame: local coordinates are the components of (p - origin) along the axes.
struct Frame {
    Vec3 origin{0.0f};
    Vec3 axisX{1, 0, 0}, axisY{0, 1, 0}, axisZ{0, 0, 1};

    Vec3 local(Vec3 p) const
    {
        const Vec3 d = p - origin;
        return {glm::dot(d, axisX), glm::dot(d, axisY), glm::dot(d, axisZ)};
    }
};

// Frame whose z axis points along `zAxis` and whose y axis is as close to `yHint` as possible.
inline Frame frameAlong(Vec3 origin, Vec3 zAxis, Vec3 yHint)
{
    Frame f;
    f.origin = origin;
    f.axisZ = glm::normalize(zAxis);
    f.axisY = glm::normalize(yHint - glm::dot(yHint, f.axisZ) * f.axisZ);
    f.axisX = glm::cross(f.axisY, f.axisZ);
    return f;
}

// Frame whose z axis points along `zAxis` and whose x axis is as close to `xHint` as possible.
inline Frame frameAlongX(Vec3 origin, Vec3 zAxis, Vec3 xHint)
{
    Frame f;
    f.origin = origin;
    f.axisZ = glm::normalize(zAxis);
    f.axisX = glm::normalize(xHint - glm::dot(xHint, f.axisZ) * f.axisZ);
    f.axisY = glm::cross(f.axisZ, f.axisX);
    return f;
}

// A smooth curve through (x, value) keys sorted by x: cubic Hermite with finite-difference
// tangents, constant beyond the ends.
class Curve {
public:
    Curve(std::initializer_list<Vec2> keys) : m_keys(keys) {}

    float operator()(float x) const
    {
        const std::size_t n = m_keys.size();
        if (x <= m_keys.front().x)
            return m_keys.front().y;
        if (x >= m_keys.back().x)
            return m_keys.back().y;
        std::size_t i = 0;
        while (x > m_keys[i + 1].x)
            ++i;
        const float h = m_keys[i + 1].x - m_keys[i].x;
        const float t = (x - m_keys[i].x) / h;
        const float m0 = tangent(i, n) * h, m1 = tangent(i + 1, n) * h;
        const float t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * m_keys[i].y + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * m_keys[i + 1].y +
               (t3 - t2) * m1;
    }

private:
    float tangent(std::size_t i, std::size_t n) const
    {
        const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 >= n ? n - 1 : i + 1;
        return (m_keys[hi].y - m_keys[lo].y) / (m_keys[hi].x - m_keys[lo].x);
    }

    std::vector<Vec2> m_keys;
};

// A tube along a polyline with a radius per node (linearly interpolated), optionally with
// haustra-like bulges: radius * (1 + amplitude * sin(2 pi s / period)) at arc length s.
struct TubeNode {
    Vec3 p;
    float radiusMm;
};

struct Tube {
    std::vector<TubeNode> nodes;
    float bulgeAmplitude = 0.0f;
    float bulgePeriodMm = 1.0f;
};

// Axis-aligned box in world millimetres.
struct Box {
    Vec3 lo{1e30f};
    Vec3 hi{-1e30f};

    static Box around(Vec3 centre, Vec3 halfSize) { return {centre - halfSize, centre + halfSize}; }
    void include(Vec3 p, float marginMm)
    {
        lo = glm::min(lo, p - Vec3(marginMm));
        hi = glm::max(hi, p + Vec3(marginMm));
    }
};

// Deterministic noise: a 32-bit integer hash and an approximately normal deviate (sum of four
// uniforms, unit variance) for each voxel index.
inline std::uint32_t hash32(std::uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

inline float normalNoise(std::uint64_t index)
{
    std::uint32_t h =
        hash32(static_cast<std::uint32_t>(index) ^ hash32(static_cast<std::uint32_t>(index >> 32) + 0x9e3779b9U));
    float sum = 0.0f;
    for (int n = 0; n < 4; ++n) {
        h = hash32(h + 0x9e3779b9U);
        sum += static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
    }
    return (sum - 2.0f) * 1.7320508f; // variance of the sum of 4 uniforms is 1/3
}

} // namespace ves::phantom
