#pragma once
// Implicit shapes and the slab painter of the procedural torso phantom (Phantom.cpp and the
// Phantom*.cpp files it assembles). All lengths are millimetres in world (RAS) space; signed
// distances are negative inside. Most distances are first-order approximations that are exact on
// the surface, which is all the partial-volume blend (about one voxel wide) needs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <glm/glm.hpp>

namespace ves::phantom {

constexpr float kPi = 3.14159265f;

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

// Voxel grid: dims, voxel size and the world position of voxel (0, 0, 0).
struct Grid {
    int nx = 0, ny = 0, nz = 0;
    float voxelMm = 1;
    Vec3 originMm{0.0f};
};

struct IndexBox {
    int i0 = 0, i1 = 0, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
    bool empty() const { return i0 >= i1 || j0 >= j1 || k0 >= k1; }
};

// Paints structures onto the z slab [k0, k1) of the output (one per thread). `Slice` holds what
// the shapes need about one axial slice; shapes are called as sdf(p, slice) and hu(p, d).
template <class Slice> class SlabCanvas {
public:
    SlabCanvas(const Grid& grid, const std::vector<Slice>& slices, int k0, int k1, float* values, std::uint8_t* labels)
        : m_grid(grid), m_slices(slices), m_k0(k0), m_k1(k1), m_values(values), m_labels(labels),
          m_halfBlendMm(0.5f * grid.voxelMm)
    {
    }

    float halfBlendMm() const { return m_halfBlendMm; }
    Vec3 world(int i, int j, int k) const { return m_grid.originMm + m_grid.voxelMm * Vec3(i, j, k); }
    std::size_t index(int i, int j, int k) const
    {
        return static_cast<std::size_t>(i) +
               static_cast<std::size_t>(m_grid.nx) *
                   (static_cast<std::size_t>(j) + static_cast<std::size_t>(m_grid.ny) * static_cast<std::size_t>(k));
    }
    float& value(std::size_t idx) { return m_values[idx]; }
    std::uint8_t& label(std::size_t idx) { return m_labels[idx]; }
    const Slice& slice(int k) const { return m_slices[static_cast<std::size_t>(k)]; }

    // Voxels whose centres lie within the box grown by the blend width, clipped to the slab.
    IndexBox indexBox(const Box& box) const
    {
        const auto lo = [&](float w, float o, int n) {
            return std::clamp(static_cast<int>(std::ceil((w - m_halfBlendMm - o) / m_grid.voxelMm)), 0, n);
        };
        const auto hi = [&](float w, float o, int n) {
            return std::clamp(static_cast<int>(std::floor((w + m_halfBlendMm - o) / m_grid.voxelMm)) + 1, 0, n);
        };
        IndexBox b{lo(box.lo.x, m_grid.originMm.x, m_grid.nx), hi(box.hi.x, m_grid.originMm.x, m_grid.nx),
                   lo(box.lo.y, m_grid.originMm.y, m_grid.ny), hi(box.hi.y, m_grid.originMm.y, m_grid.ny),
                   lo(box.lo.z, m_grid.originMm.z, m_grid.nz), hi(box.hi.z, m_grid.originMm.z, m_grid.nz)};
        b.k0 = std::max(b.k0, m_k0);
        b.k1 = std::min(b.k1, m_k1);
        return b;
    }

    IndexBox slabBox() const { return {0, m_grid.nx, 0, m_grid.ny, m_k0, m_k1}; }

    // visit(index, world position, slice) for every voxel of the box.
    template <class Visit> void forEachVoxel(const IndexBox& b, Visit&& visit)
    {
        for (int k = b.k0; k < b.k1; ++k) {
            const Slice& s = slice(k);
            for (int j = b.j0; j < b.j1; ++j) {
                std::size_t idx = index(b.i0, j, k);
                for (int i = b.i0; i < b.i1; ++i, ++idx)
                    visit(idx, world(i, j, k), s);
            }
        }
    }

    // Blends one voxel towards `valueHu` by the coverage at signed distance d; labels its centre.
    void blend(std::size_t idx, std::uint8_t labelValue, float d, float valueHu)
    {
        m_values[idx] += (valueHu - m_values[idx]) * coverage(d, m_halfBlendMm);
        if (d < 0.0f)
            m_labels[idx] = labelValue;
    }

    // A structure given by sdf(p, slice) and huOf(p, d), evaluated inside `box` only.
    template <class Sdf, class Hu> void paint(std::uint8_t labelValue, const Box& box, Sdf&& sdf, Hu&& huOf)
    {
        forEachVoxel(indexBox(box), [&](std::size_t idx, const Vec3& p, const Slice& s) {
            const float d = sdf(p, s);
            if (d < m_halfBlendMm)
                blend(idx, labelValue, d, huOf(p, d));
        });
    }

    // The union of tubes: distances are rasterized segment by segment into a scratch buffer over
    // the tubes' bounding box, then intersected with clip(p, slice) and painted.
    template <class Clip, class Hu>
    void paintTubes(std::uint8_t labelValue, const std::vector<Tube>& tubes, Clip&& clip, Hu&& huOf)
    {
        Box box;
        for (const Tube& t : tubes)
            for (const TubeNode& n : t.nodes)
                box.include(n.p, n.radiusMm * (1.0f + t.bulgeAmplitude));
        const IndexBox b = indexBox(box);
        if (b.empty())
            return;
        const int sx = b.i1 - b.i0, sy = b.j1 - b.j0;
        m_scratch.assign(
            static_cast<std::size_t>(sx) * static_cast<std::size_t>(sy) * static_cast<std::size_t>(b.k1 - b.k0), 1e30f);
        const auto scratchIndex = [&](int i, int j, int k) {
            return static_cast<std::size_t>(i - b.i0) +
                   static_cast<std::size_t>(sx) * (static_cast<std::size_t>(j - b.j0) +
                                                   static_cast<std::size_t>(sy) * static_cast<std::size_t>(k - b.k0));
        };
        for (const Tube& t : tubes) {
            float arcMm = 0.0f;
            for (std::size_t n = 0; n + 1 < t.nodes.size(); ++n) {
                const TubeNode& a = t.nodes[n];
                const TubeNode& c = t.nodes[n + 1];
                const float lengthMm = glm::length(c.p - a.p);
                Box segment;
                segment.include(a.p, a.radiusMm * (1.0f + t.bulgeAmplitude));
                segment.include(c.p, c.radiusMm * (1.0f + t.bulgeAmplitude));
                IndexBox sb = indexBox(segment);
                sb = {std::max(sb.i0, b.i0), std::min(sb.i1, b.i1), std::max(sb.j0, b.j0),
                      std::min(sb.j1, b.j1), std::max(sb.k0, b.k0), std::min(sb.k1, b.k1)};
                for (int k = sb.k0; k < sb.k1; ++k)
                    for (int j = sb.j0; j < sb.j1; ++j)
                        for (int i = sb.i0; i < sb.i1; ++i) {
                            float u = 0.0f;
                            const float dist = segmentDistance(world(i, j, k), a.p, c.p, u);
                            float r = mix(a.radiusMm, c.radiusMm, u);
                            if (t.bulgeAmplitude > 0.0f)
                                r *= 1.0f +
                                     t.bulgeAmplitude * std::sin(2.0f * kPi * (arcMm + u * lengthMm) / t.bulgePeriodMm);
                            float& best = m_scratch[scratchIndex(i, j, k)];
                            best = std::min(best, dist - r);
                        }
                arcMm += lengthMm;
            }
        }
        for (int k = b.k0; k < b.k1; ++k) {
            const Slice& s = slice(k);
            for (int j = b.j0; j < b.j1; ++j)
                for (int i = b.i0; i < b.i1; ++i) {
                    float d = m_scratch[scratchIndex(i, j, k)];
                    if (d >= m_halfBlendMm)
                        continue;
                    const Vec3 p = world(i, j, k);
                    d = std::max(d, clip(p, s));
                    if (d < m_halfBlendMm)
                        blend(index(i, j, k), labelValue, d, huOf(p, d));
                }
        }
    }

private:
    const Grid& m_grid;
    const std::vector<Slice>& m_slices;
    int m_k0, m_k1;
    float* m_values;
    std::uint8_t* m_labels;
    float m_halfBlendMm;
    std::vector<float> m_scratch;
};

} // namespace ves::phantom
