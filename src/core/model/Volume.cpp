#include "core/model/Volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "core/Error.hpp"

namespace ves {

std::string toString(ScalarType type)
{
    switch (type) {
    case ScalarType::Int8:
        return "int8";
    case ScalarType::UInt8:
        return "uint8";
    case ScalarType::Int16:
        return "int16";
    case ScalarType::UInt16:
        return "uint16";
    case ScalarType::Int32:
        return "int32";
    case ScalarType::UInt32:
        return "uint32";
    case ScalarType::Int64:
        return "int64";
    case ScalarType::UInt64:
        return "uint64";
    case ScalarType::Float32:
        return "float32";
    case ScalarType::Float64:
        return "float64";
    }
    return "unknown";
}

std::size_t VolumeGrid::voxelCount() const
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
        return 0;
    return static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * static_cast<std::size_t>(dims.z);
}

glm::dvec3 VolumeGrid::spacingMm() const
{
    return {glm::length(glm::dvec3(voxelToWorld[0])), glm::length(glm::dvec3(voxelToWorld[1])),
            glm::length(glm::dvec3(voxelToWorld[2]))};
}

double VolumeGrid::minSpacingMm() const
{
    // The distance between neighbouring planes of voxel centres along each axis: the volume of a
    // voxel cell over the area of its face. Equal to the axis length on an orthogonal grid, shorter
    // on a sheared one (a gantry-tilted series), where it is what sampling must resolve.
    const glm::dmat3 axes(voxelToWorld);
    const double cellMm3 = std::abs(glm::determinant(axes));
    const glm::dvec3 s = spacingMm();
    double smallest = std::min({s.x, s.y, s.z});
    for (int a = 0; a < 3; ++a) {
        const double faceMm2 = glm::length(glm::cross(axes[(a + 1) % 3], axes[(a + 2) % 3]));
        if (faceMm2 > 0.0)
            smallest = std::min(smallest, cellMm3 / faceMm2);
    }
    return smallest;
}

glm::dvec3 VolumeGrid::worldOf(const glm::dvec3& voxel) const
{
    return glm::dvec3(voxelToWorld * glm::dvec4(voxel, 1.0));
}

void voxelBoxMm(const VolumeGrid& grid, glm::dvec3& lowMm, glm::dvec3& highMm)
{
    lowMm = glm::dvec3(std::numeric_limits<double>::max());
    highMm = glm::dvec3(std::numeric_limits<double>::lowest());
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 voxel(c & 1 ? grid.dims.x - 0.5 : -0.5, c & 2 ? grid.dims.y - 0.5 : -0.5,
                               c & 4 ? grid.dims.z - 0.5 : -0.5);
        const glm::dvec3 world = grid.worldOf(voxel);
        lowMm = glm::min(lowMm, world);
        highMm = glm::max(highMm, world);
    }
}

double halfLongestDiagonalMm(const glm::dmat3& axes)
{
    double longest = 0.0;
    for (const double sx : {-1.0, 1.0})
        for (const double sy : {-1.0, 1.0})
            longest = std::max(longest, glm::length(axes * glm::dvec3(sx, sy, 1.0)));
    return 0.5 * longest;
}

bool VolumeGrid::sameGridAs(const VolumeGrid& other, double toleranceMm) const
{
    if (dims != other.dims)
        return false;
    const glm::dvec3 corner(dims - 1);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 v((c & 1) ? corner.x : 0.0, (c & 2) ? corner.y : 0.0, (c & 4) ? corner.z : 0.0);
        if (glm::length(worldOf(v) - other.worldOf(v)) > toleranceMm)
            return false;
    }
    return true;
}

double sameGridToleranceMm(const VolumeGrid& a, const VolumeGrid& b)
{
    return kSameGridVoxelFraction * std::min(a.minSpacingMm(), b.minSpacingMm());
}

namespace {

// The numbers joined by `sep`, with `digits` significant digits (no "-0").
std::string joinNumbers(const std::vector<double>& values, int digits, const char* sep)
{
    std::string out;
    for (std::size_t i = 0; i < values.size(); ++i) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.*g", digits, values[i] + 0.0);
        out += (i ? sep : "") + std::string(std::strcmp(buf, "-0") == 0 ? "0" : buf);
    }
    return out;
}

// `a` and `b` printed with the fewest significant digits (at least 4) that tell them apart, so a
// message never shows two identical numbers for values that differ.
std::pair<std::string, std::string> formatApart(const std::vector<double>& a, const std::vector<double>& b,
                                                const char* sep)
{
    for (int digits = 4;; ++digits) {
        std::string fa = joinNumbers(a, digits, sep), fb = joinNumbers(b, digits, sep);
        if (fa != fb || a == b || digits >= 17)
            return {std::move(fa), std::move(fb)};
    }
}

std::vector<double> components(const glm::dvec3& v)
{
    return {v.x, v.y, v.z};
}

std::string indexText(const glm::ivec3& v)
{
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

std::string dimsText(const glm::ivec3& d)
{
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

// Index in `to` of voxel `v` of `from` under the axis mapping of `p`.
glm::dvec3 mappedIndex(const GridPlacement& p, const glm::dvec3& v)
{
    glm::dvec3 idx(0.0);
    for (int a = 0; a < 3; ++a) {
        const int b = p.axisOf[static_cast<std::size_t>(a)];
        idx[b] = p.offset[b] + p.step[static_cast<std::size_t>(a)] * v[a];
    }
    return idx;
}

GridPlacement placeGridWithin(const VolumeGrid& from, const VolumeGrid& to, std::string_view toName, double toleranceMm)
{
    GridPlacement p;
    // Each axis of `from` in `to`'s voxel units: on the lattice it is a unit step along one axis.
    const glm::dmat4 fromToTo = glm::inverse(to.voxelToWorld) * from.voxelToWorld;
    bool mapped = true;
    std::array<bool, 3> used{false, false, false};
    for (int a = 0; a < 3 && mapped; ++a) {
        const glm::dvec3 column(fromToTo[a]);
        int b = 0;
        for (int c = 1; c < 3; ++c)
            if (std::abs(column[c]) > std::abs(column[b]))
                b = c;
        if (!(std::abs(column[b]) > 1e-9) || used[static_cast<std::size_t>(b)]) {
            mapped = false;
            break;
        }
        used[static_cast<std::size_t>(b)] = true;
        p.axisOf[static_cast<std::size_t>(a)] = b;
        p.step[static_cast<std::size_t>(a)] = column[b] < 0.0 ? -1 : 1;
    }
    const glm::dvec3 origin(fromToTo[3]);
    for (int b = 0; b < 3 && mapped; ++b) {
        if (!(std::abs(origin[b]) < 1e8)) { // int indices stay far from overflow (axes <= 2^28)
            mapped = false;
            break;
        }
        p.offset[b] = static_cast<int>(std::lround(origin[b]));
    }
    // The corner farthest from its lattice partner; a box at least 2 voxels long on every axis, so
    // that a one-slice grid still has its spacing checked.
    double worstMm = 0.0;
    glm::ivec3 worstCorner(0);
    if (mapped) {
        const glm::dvec3 far(glm::max(from.dims - 1, glm::ivec3(1)));
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 v((c & 1) ? far.x : 0.0, (c & 2) ? far.y : 0.0, (c & 4) ? far.z : 0.0);
            const double d = glm::length(from.worldOf(v) - to.worldOf(mappedIndex(p, v)));
            if (!(d < worstMm)) { // ties go to the far corner, which the user can find
                worstMm = d;
                worstCorner = glm::ivec3(v);
            }
        }
        p.onLattice = worstMm <= toleranceMm;
    }
    if (p.onLattice) {
        const glm::ivec3 first(mappedIndex(p, glm::dvec3(0.0)));
        const glm::ivec3 last(mappedIndex(p, glm::dvec3(from.dims - 1)));
        p.boxLow = glm::min(first, last);
        p.boxHigh = glm::max(first, last);
        p.sameVoxels = p.boxLow == glm::ivec3(0) && p.boxHigh == to.dims - 1;
        p.identity = p.sameVoxels && p.axisOf == std::array<int, 3>{0, 1, 2} && p.step == std::array<int, 3>{1, 1, 1};
        return p;
    }

    // Not on the lattice: say which numbers differ.
    const std::string other(toName);
    std::vector<std::string> parts;
    if (from.dims != to.dims)
        parts.push_back("dims " + dimsText(from.dims) + " vs the " + other + "'s " + dimsText(to.dims));
    if (mapped && worstMm > 0.0) {
        const glm::ivec3 partner(glm::round(mappedIndex(p, glm::dvec3(worstCorner))));
        const auto [d, t] = formatApart({worstMm}, {toleranceMm}, "");
        parts.push_back("corner " + indexText(worstCorner) + " is " + d + " mm from the " + other + "'s voxel " +
                        indexText(partner) + " (allowed: " + t + " mm, a quarter of the smallest voxel spacing)");
    }
    const glm::dvec3 fromSpacing = from.spacingMm(), toSpacing = to.spacingMm();
    glm::dvec3 toSpacingAlong = toSpacing; // `to`'s spacing along the axes `from`'s map to
    if (mapped)
        for (int a = 0; a < 3; ++a)
            toSpacingAlong[a] = toSpacing[p.axisOf[static_cast<std::size_t>(a)]];
    const bool spacingDiffers = glm::length(fromSpacing - toSpacingAlong) > 1e-9 * glm::length(toSpacing);
    if (spacingDiffers) {
        const auto [f, t] = formatApart(components(fromSpacing), components(toSpacing), "x");
        parts.push_back("spacing " + f + " vs " + t + " mm");
    }
    double worstDegrees = 0.0;
    for (int a = 0; a < 3; ++a) {
        const int b = mapped ? p.axisOf[static_cast<std::size_t>(a)] : a;
        const glm::dvec3 u = glm::normalize(glm::dvec3(from.voxelToWorld[a]));
        const glm::dvec3 w = glm::normalize(glm::dvec3(to.voxelToWorld[b]));
        const double cosine = std::clamp(std::abs(glm::dot(u, w)), 0.0, 1.0);
        worstDegrees = std::max(worstDegrees, glm::degrees(std::acos(cosine)));
    }
    if (worstDegrees > 1e-6) {
        const auto [g, z] = formatApart({worstDegrees}, {0.0}, "");
        parts.push_back("voxel axes turned by up to " + g + " degrees against the " + other + "'s");
    }
    if (mapped && !spacingDiffers && worstDegrees <= 1e-6) {          // then the origin is off the lattice
        const glm::dvec3 fraction = origin - glm::ceil(origin - 0.5); // in (-0.5, 0.5]
        if (glm::length(fraction) > 1e-6) {
            const auto [f, z] = formatApart(components(fraction), {0.0, 0.0, 0.0}, ", ");
            parts.push_back("its origin is (" + f + ") voxels off the " + other + "'s voxel centres");
        }
    }
    const glm::dvec3 fromOrigin = from.worldOf(glm::dvec3(0.0)), toOrigin = to.worldOf(glm::dvec3(0.0));
    if (fromOrigin != toOrigin) {
        const auto [f, t] = formatApart(components(fromOrigin), components(toOrigin), ", ");
        parts.push_back("origin (" + f + ") vs (" + t + ") mm");
    }
    for (std::size_t i = 0; i < parts.size(); ++i)
        p.difference += (i ? "; " : "") + parts[i];
    return p;
}

} // namespace

GridPlacement placeGrid(const VolumeGrid& from, const VolumeGrid& to, std::string_view toName)
{
    return placeGridWithin(from, to, toName, sameGridToleranceMm(from, to));
}

bool VolumeGrid::samePhysicalGridAs(const VolumeGrid& other, double toleranceMm) const
{
    return placeGridWithin(*this, other, "other", toleranceMm).sameVoxels;
}

std::string VolumeGrid::describe() const
{
    std::ostringstream out;
    const glm::dvec3 s = spacingMm();
    const glm::dvec3 o = worldOf(glm::dvec3(0.0));
    out << dims.x << "x" << dims.y << "x" << dims.z << " voxels, spacing " << s.x << "x" << s.y << "x" << s.z
        << " mm, origin (" << o.x << ", " << o.y << ", " << o.z << ") mm";
    return out.str();
}

std::pair<float, float> Volume::valueRange() const
{
    if (values.empty())
        return {0.0f, 0.0f};
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return {*lo, *hi};
}

int LabelMap::segmentOfValue(std::int64_t value) const
{
    const auto it = std::lower_bound(labelValues.begin() + 1, labelValues.end(), value);
    if (value == 0)
        return 0;
    if (it == labelValues.end() || *it != value)
        return -1;
    return static_cast<int>(it - labelValues.begin());
}

template <typename T>
LabelMap makeLabelMap(const VolumeGrid& grid, ScalarType sourceType, const std::vector<T>& rawValues,
                      const std::string& sourceName)
{
    if (rawValues.size() != grid.voxelCount())
        throw LoadError(sourceName + ": label map holds " + std::to_string(rawValues.size()) +
                        " voxels but its grid (" + grid.describe() + ") needs " + std::to_string(grid.voxelCount()));
    LabelMap map;
    map.grid = grid;
    map.sourceType = sourceType;
    std::vector<std::int64_t> distinct;
    {
        std::map<std::int64_t, std::size_t> counts;
        std::int64_t last = 0;
        bool haveLast = false;
        std::size_t runLength = 0;
        for (const T raw : rawValues) {
            const auto v = static_cast<std::int64_t>(raw);
            if (haveLast && v == last) {
                ++runLength;
                continue;
            }
            if (haveLast)
                counts[last] += runLength;
            last = v;
            haveLast = true;
            runLength = 1;
        }
        if (haveLast)
            counts[last] += runLength;
        map.voxelCounts.assign(1, counts.count(0) ? counts[0] : 0);
        for (const auto& [value, count] : counts) {
            if (value == 0)
                continue;
            distinct.push_back(value);
            map.voxelCounts.push_back(count);
        }
    }
    if (distinct.size() > 65535)
        throw LoadError(sourceName + ": label map has " + std::to_string(distinct.size()) +
                        " distinct labels; at most 65535 are supported. Is this a CT image given as a label map?");
    map.labelValues.assign(1, 0);
    map.labelValues.insert(map.labelValues.end(), distinct.begin(), distinct.end());
    map.segmentIndex.resize(rawValues.size());
    std::int64_t lastValue = 0;
    std::uint16_t lastIndex = 0;
    for (std::size_t i = 0; i < rawValues.size(); ++i) {
        const auto v = static_cast<std::int64_t>(rawValues[i]);
        if (v != lastValue) {
            lastValue = v;
            lastIndex = static_cast<std::uint16_t>(map.segmentOfValue(v));
        }
        map.segmentIndex[i] = lastIndex;
    }
    return map;
}

template LabelMap makeLabelMap(const VolumeGrid&, ScalarType, const std::vector<std::int8_t>&, const std::string&);
template LabelMap makeLabelMap(const VolumeGrid&, ScalarType, const std::vector<std::uint8_t>&, const std::string&);
template LabelMap makeLabelMap(const VolumeGrid&, ScalarType, const std::vector<std::int16_t>&, const std::string&);
template LabelMap makeLabelMap(const VolumeGrid&, ScalarType, const std::vector<std::uint16_t>&, const std::string&);
template LabelMap makeLabelMap(const VolumeGrid&, ScalarType, const std::vector<std::int32_t>&, const std::string&);
template LabelMap makeLabelMap(const VolumeGrid&, ScalarType, const std::vector<std::uint32_t>&, const std::string&);

LabelMap makeLabelMap(const VolumeGrid& grid, ScalarType sourceType, const std::vector<std::int64_t>& rawValues,
                      const std::string& sourceName)
{
    return makeLabelMap<std::int64_t>(grid, sourceType, rawValues, sourceName);
}

LabelMap alignLabelMapToGrid(const LabelMap& labels, const VolumeGrid& target, const std::string& sourceName,
                             Diagnostics& diagnostics)
{
    const GridPlacement p = placeGrid(labels.grid, target);
    if (!p.onLattice)
        throw LoadError(sourceName + ": the label map is on a different grid than the CT: " + p.difference +
                        ". Use the label map that was computed from this CT, or resample it onto the CT.");
    if (p.identity) {
        LabelMap out = labels;
        out.grid = target; // within the tolerance: the renderers then see one grid
        return out;
    }
    const glm::ivec3 overlapLow = glm::max(p.boxLow, glm::ivec3(0));
    const glm::ivec3 overlapHigh = glm::min(p.boxHigh, target.dims - 1);
    if (glm::any(glm::greaterThan(overlapLow, overlapHigh)))
        throw LoadError(sourceName + ": the label map lies wholly outside the CT: it covers voxels " +
                        indexText(p.boxLow) + " to " + indexText(p.boxHigh) + " of the CT's grid, which has " +
                        dimsText(target.dims) + " voxels. Use the label map that was computed from this CT.");

    LabelMap out;
    out.grid = target;
    out.sourceType = labels.sourceType;
    out.segmentIndex.assign(target.voxelCount(), 0);
    std::size_t lostLabelled = 0;
    const glm::ivec3 d = labels.grid.dims;
    const auto at = [&](int a) { return p.axisOf[static_cast<std::size_t>(a)]; };
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const std::uint16_t segment = labels.at(i, j, k);
                const int src[3] = {i, j, k};
                glm::ivec3 dst(0);
                for (int a = 0; a < 3; ++a)
                    dst[at(a)] = p.offset[at(a)] + p.step[static_cast<std::size_t>(a)] * src[a];
                if (glm::any(glm::lessThan(dst, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(dst, target.dims))) {
                    lostLabelled += segment != 0;
                    continue;
                }
                out.segmentIndex[static_cast<std::size_t>(dst.x) +
                                 static_cast<std::size_t>(target.dims.x) *
                                     (static_cast<std::size_t>(dst.y) + static_cast<std::size_t>(target.dims.y) *
                                                                            static_cast<std::size_t>(dst.z))] = segment;
            }

    // Counts as placed; segments cropped away entirely are dropped, so that every listed label
    // value occurs in the map.
    std::vector<std::size_t> counts(labels.segmentCount(), 0);
    for (const std::uint16_t s : out.segmentIndex)
        ++counts[s];
    std::vector<std::uint16_t> renumbered(labels.segmentCount(), 0);
    out.labelValues.assign(1, 0);
    out.voxelCounts.assign(1, counts[0]);
    std::size_t structuresLost = 0;
    for (std::size_t s = 1; s < counts.size(); ++s) {
        if (counts[s] == 0) {
            ++structuresLost;
            continue;
        }
        renumbered[s] = static_cast<std::uint16_t>(out.labelValues.size());
        out.labelValues.push_back(labels.labelValues[s]);
        out.voxelCounts.push_back(counts[s]);
    }
    if (structuresLost > 0)
        for (std::uint16_t& s : out.segmentIndex)
            s = renumbered[s];

    if (p.sameVoxels)
        return out; // the same voxels in another axis order or direction
    if (p.insideTarget(target.dims)) {
        diagnostics.warn(sourceName + ": the label map covers " + dimsText(d) + " of the CT's " +
                         dimsText(target.dims) + " voxels (a cropped segmentation); it was placed at voxel offset " +
                         indexText(p.boxLow) + " of the CT and the CT around it is background");
        return out;
    }
    std::string lost = std::to_string(lostLabelled) + " labelled voxels outside the CT were dropped";
    if (structuresLost > 0)
        lost += " (" + std::to_string(structuresLost) + " structures lay wholly outside and are gone)";
    diagnostics.warn(sourceName + ": the label map reaches outside the CT: it covers voxels " + indexText(p.boxLow) +
                     " to " + indexText(p.boxHigh) + " of the CT's grid, which has " + dimsText(target.dims) +
                     " voxels; it was cropped to the CT and " + lost);
    return out;
}

} // namespace ves
