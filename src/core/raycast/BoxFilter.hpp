#pragma once
// Minimum and maximum box filters on a voxel grid (x fastest, then y, then z), in place: afterwards
// each voxel holds the minimum (or maximum) of the input over the box of Chebyshev `radius` around
// it, clamped at the faces (a window reaching past a face holds the edge voxel again, which does
// not change a minimum or a maximum). Separable: one pass per axis, each reading whole rows or
// planes in memory order, on every core (core/util/ParallelFor). Two passes of radius r and s
// equal one of radius r + s.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/util/ParallelFor.hpp"

namespace ves::boxfilter {

template <typename T> struct Min {
    T operator()(T a, T b) const { return std::min(a, b); }
};
template <typename T> struct Max {
    T operator()(T a, T b) const { return std::max(a, b); }
};

namespace detail {

// dst[i] = pick(dst[i], src[i]) for a row of n values.
template <typename T, typename Pick> void combineRow(T* dst, const T* src, std::size_t n, Pick pick)
{
    for (std::size_t i = 0; i < n; ++i)
        dst[i] = pick(dst[i], src[i]);
}

// Along x: each row through a scratch copy of itself.
template <typename T, typename Pick> void filterX(std::vector<T>& v, const glm::ivec3& dims, int radius, Pick pick)
{
    const int nx = dims.x;
    parallelFor(0, dims.z, [&](int z0, int z1) {
        std::vector<T> line(static_cast<std::size_t>(nx));
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < dims.y; ++y) {
                T* row = v.data() + static_cast<std::size_t>(nx) * (y + static_cast<std::size_t>(dims.y) * z);
                std::copy(row, row + nx, line.begin());
                for (int x = 0; x < nx; ++x) {
                    T m = line[static_cast<std::size_t>(x)];
                    for (int d = std::max(0, x - radius); d <= std::min(nx - 1, x + radius); ++d)
                        m = pick(m, line[static_cast<std::size_t>(d)]);
                    row[x] = m;
                }
            }
    });
}

// Along y: each plane through a scratch copy of itself, whole rows at a time.
template <typename T, typename Pick> void filterY(std::vector<T>& v, const glm::ivec3& dims, int radius, Pick pick)
{
    const std::size_t nx = static_cast<std::size_t>(dims.x);
    const std::size_t planeSize = nx * static_cast<std::size_t>(dims.y);
    parallelFor(0, dims.z, [&](int z0, int z1) {
        std::vector<T> plane(planeSize);
        for (int z = z0; z < z1; ++z) {
            T* out = v.data() + planeSize * static_cast<std::size_t>(z);
            std::copy(out, out + planeSize, plane.begin());
            for (int y = 0; y < dims.y; ++y)
                for (int d = std::max(0, y - radius); d <= std::min(dims.y - 1, y + radius); ++d)
                    if (d != y)
                        combineRow(out + nx * static_cast<std::size_t>(y),
                                   plane.data() + nx * static_cast<std::size_t>(d), nx, pick);
        }
    });
}

// Along z: planes are combined in place; each thread first saves the input planes its slab reads
// outside itself (up to `radius` on each side), and inside its slab keeps the input planes it has
// overwritten in a ring of radius + 1 planes.
template <typename T, typename Pick> void filterZ(std::vector<T>& v, const glm::ivec3& dims, int radius, Pick pick)
{
    const std::size_t planeSize = static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y);
    const int nz = dims.z;
    const auto planeAt = [&](int z) { return v.data() + planeSize * static_cast<std::size_t>(z); };
    // Slabs fixed here. Before any plane is overwritten, each slab saves the input planes it reads
    // outside itself, which other slabs overwrite: up to `radius` before its start and after its end.
    const int slabCount = std::min(8, nz);
    const auto slabBounds = [&](int s) { return std::pair(nz * s / slabCount, nz * (s + 1) / slabCount); };
    std::vector<std::vector<T>> before(static_cast<std::size_t>(slabCount)), after(before.size());
    for (int s = 0; s < slabCount; ++s) {
        const int first = slabBounds(s).first, last = slabBounds(s).second;
        const int beforeStart = std::max(0, first - radius), afterEnd = std::min(nz, last + radius);
        before[static_cast<std::size_t>(s)].assign(planeAt(beforeStart), planeAt(first));
        after[static_cast<std::size_t>(s)].assign(planeAt(last), planeAt(afterEnd));
    }
    parallelFor(0, slabCount, [&](int s0, int s1) {
        std::vector<T> ring(planeSize * static_cast<std::size_t>(radius + 1));
        std::vector<T> result(planeSize);
        const auto ringSlot = [&](int z) {
            return ring.data() + planeSize * static_cast<std::size_t>(z % (radius + 1));
        };
        for (int s = s0; s < s1; ++s) {
            const int first = slabBounds(s).first, last = slabBounds(s).second;
            const int beforeStart = std::max(0, first - radius);
            for (int z = first; z < last; ++z) {
                // Input plane zz: saved before the slab, in the ring (overwritten already), in place
                // (not yet overwritten) or saved after the slab.
                const auto inputPlane = [&](int zz) -> const T* {
                    if (zz < first)
                        return before[static_cast<std::size_t>(s)].data() +
                               planeSize * static_cast<std::size_t>(zz - beforeStart);
                    if (zz >= last)
                        return after[static_cast<std::size_t>(s)].data() +
                               planeSize * static_cast<std::size_t>(zz - last);
                    return zz < z ? ringSlot(zz) : planeAt(zz);
                };
                std::copy(planeAt(z), planeAt(z) + planeSize, result.begin());
                for (int d = std::max(0, z - radius); d <= std::min(nz - 1, z + radius); ++d)
                    if (d != z)
                        combineRow(result.data(), inputPlane(d), planeSize, pick);
                std::copy(planeAt(z), planeAt(z) + planeSize, ringSlot(z));
                std::copy(result.begin(), result.end(), planeAt(z));
            }
        }
    });
}

} // namespace detail

template <typename T, typename Pick>
void filterInPlace(std::vector<T>& values, const glm::ivec3& dims, int radius, Pick pick)
{
    if (radius <= 0 || values.empty())
        return;
    detail::filterX(values, dims, radius, pick);
    detail::filterY(values, dims, radius, pick);
    detail::filterZ(values, dims, radius, pick);
}

} // namespace ves::boxfilter
