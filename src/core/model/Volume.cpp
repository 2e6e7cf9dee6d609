#include "core/model/Volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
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
    const glm::dvec3 s = spacingMm();
    return std::min({s.x, s.y, s.z});
}

glm::dvec3 VolumeGrid::worldOf(const glm::dvec3& voxel) const
{
    return glm::dvec3(voxelToWorld * glm::dvec4(voxel, 1.0));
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

namespace {

// For each axis of `from`, the axis of `to` it maps to and whether it is reversed, when the two
// grids share physical voxel centres. Returns false when they do not.
bool findAxisMapping(const VolumeGrid& from, const VolumeGrid& to, double toleranceMm, std::array<int, 3>& axisOf,
                     std::array<bool, 3>& flipped)
{
    const glm::dmat4 worldToVoxel = glm::inverse(to.voxelToWorld);
    // Voxel index in `to` of each unit step along each axis of `from`.
    const glm::dmat4 fromToTo = worldToVoxel * from.voxelToWorld;
    std::array<bool, 3> used{false, false, false};
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 column(fromToTo[a]);
        int best = -1;
        for (int b = 0; b < 3; ++b) {
            const double off = std::abs(column[(b + 1) % 3]) + std::abs(column[(b + 2) % 3]);
            if (std::abs(std::abs(column[b]) - 1.0) < 1e-4 && off < 1e-4)
                best = b;
        }
        if (best < 0 || used[static_cast<std::size_t>(best)])
            return false;
        used[static_cast<std::size_t>(best)] = true;
        axisOf[static_cast<std::size_t>(a)] = best;
        flipped[static_cast<std::size_t>(a)] = column[best] < 0.0;
        if (from.dims[a] != to.dims[best])
            return false;
    }
    // The origin of `from` must land on a corner voxel of `to`.
    const glm::dvec3 origin(fromToTo[3]);
    for (int a = 0; a < 3; ++a) {
        const int b = axisOf[static_cast<std::size_t>(a)];
        const double expected = flipped[static_cast<std::size_t>(a)] ? to.dims[b] - 1.0 : 0.0;
        if (std::abs(origin[b] - expected) * to.spacingMm()[b] > toleranceMm)
            return false;
    }
    return true;
}

} // namespace

bool VolumeGrid::samePhysicalGridAs(const VolumeGrid& other, double toleranceMm) const
{
    std::array<int, 3> axisOf{};
    std::array<bool, 3> flipped{};
    return findAxisMapping(*this, other, toleranceMm, axisOf, flipped);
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

LabelMap alignLabelMapToGrid(const LabelMap& labels, const VolumeGrid& target, const std::string& sourceName)
{
    if (labels.grid.sameGridAs(target))
        return labels;
    std::array<int, 3> axisOf{};
    std::array<bool, 3> flipped{};
    if (!findAxisMapping(labels.grid, target, 0.5 * target.minSpacingMm(), axisOf, flipped))
        throw LoadError(sourceName +
                        ": the label map is on a different grid than the CT (labels: " + labels.grid.describe() +
                        "; CT: " + target.describe() + "). Use the label map that was computed from this CT.");
    LabelMap out = labels;
    out.grid = target;
    const glm::ivec3 d = labels.grid.dims;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const int src[3] = {i, j, k};
                int dst[3] = {0, 0, 0};
                for (int a = 0; a < 3; ++a) {
                    const int b = axisOf[static_cast<std::size_t>(a)];
                    dst[b] = flipped[static_cast<std::size_t>(a)] ? target.dims[b] - 1 - src[a] : src[a];
                }
                out.segmentIndex[static_cast<std::size_t>(dst[0]) +
                                 static_cast<std::size_t>(target.dims.x) *
                                     (static_cast<std::size_t>(dst[1]) +
                                      static_cast<std::size_t>(target.dims.y) * static_cast<std::size_t>(dst[2]))] =
                    labels.at(i, j, k);
            }
    return out;
}

} // namespace ves
