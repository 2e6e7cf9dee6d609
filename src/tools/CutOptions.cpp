#include "tools/CutOptions.hpp"

#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "core/SettingRanges.hpp"

namespace ves {

std::optional<std::string> parseCutOption(const std::string& text, CutOptions& options)
{
    CutRequest request;
    request.text = text;
    const std::size_t colon = text.find(':');
    const std::optional<SliceOrientation> orientation = sliceOrientationFromString(text.substr(0, colon));
    if (!orientation)
        return "--cut needs axial, coronal or sagittal, optionally with :MM (e.g. coronal:20), got '" + text + "'";
    request.orientation = *orientation;
    if (colon != std::string::npos) {
        const std::optional<double> mm = parseNumber(text.substr(colon + 1));
        if (!mm || !std::isfinite(*mm))
            return "--cut " + text + ": the position after ':' must be a number of mm, got '" + text.substr(colon + 1) +
                   "'";
        request.positionMm = *mm;
    }
    if (options.planes.size() >= kMaxCutPlanes)
        return "--cut " + text + ": at most " + std::to_string(kMaxCutPlanes) + " cut planes can be on at once";
    options.planes.push_back(request);
    return std::nullopt;
}

std::optional<std::string> parseCropOption(const std::string& text, CutOptions& options)
{
    std::vector<double> values;
    std::string item;
    std::istringstream in(text);
    while (std::getline(in, item, ',')) {
        const std::optional<double> v = parseNumber(item);
        if (!v || !std::isfinite(*v))
            return "--crop needs six numbers of mm, x0,x1,y0,y1,z0,z1 (world RAS), got '" + item + "' in '" + text +
                   "'";
        values.push_back(*v);
    }
    if (values.size() != 6 || (!text.empty() && text.back() == ','))
        return "--crop needs six comma-separated numbers of mm, x0,x1,y0,y1,z0,z1 (world RAS), got '" + text + "'";
    CropBox box;
    box.enabled = true;
    box.minMm = {values[0], values[2], values[4]};
    box.maxMm = {values[1], values[3], values[5]};
    Cuts check;
    check.crop = box;
    if (const std::string why = invalidReason(check); !why.empty())
        return "--crop " + text + ": " + why;
    options.crop = box;
    return std::nullopt;
}

std::optional<std::string> parseCutFaceOption(const std::string& text, CutOptions& options)
{
    const std::optional<CutFace> face = cutFaceFromString(text);
    if (!face)
        return "--cut-face needs ct (the CT's grey under --window) or labels (the structures' colours), got '" + text +
               "'";
    options.face = *face;
    return std::nullopt;
}

void applyCutOptions(const CutOptions& options, const VolumeGrid& grid, Scene& scene)
{
    Cuts cuts = scene.cuts;
    if (!options.planes.empty())
        cuts.planes.clear();
    for (const CutRequest& request : options.planes) {
        const SliceGeometry centre = SliceGeometry::atCentre(grid, request.orientation);
        const int axis = normalWorldAxis(request.orientation);
        double mm = centre.positionMm();
        if (request.positionMm) {
            mm = *request.positionMm;
            // The volume's extent along the axis: the boxes of its voxels.
            const double low = centre.firstPositionMm() - 0.5 * centre.stepMm();
            const double high = centre.lastPositionMm() + 0.5 * centre.stepMm();
            if (mm < low || mm > high) {
                std::ostringstream message;
                message.imbue(std::locale::classic());
                message << "--cut " << request.text << ": the plane is outside the volume, which runs from " << low
                        << " to " << high << " mm along world "
                        << "xyz"[axis] << " (RAS); give a position in that range, or none for the centre";
                throw std::runtime_error(message.str());
            }
        }
        cuts.planes.push_back(CutPlane::alongWorldAxis(axis, mm));
    }
    if (options.crop) {
        // The world box of the volume's voxels (their 8 outer corners).
        glm::dvec3 low(1e300), high(-1e300);
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 voxel(c & 1 ? grid.dims.x - 0.5 : -0.5, c & 2 ? grid.dims.y - 0.5 : -0.5,
                                   c & 4 ? grid.dims.z - 0.5 : -0.5);
            const glm::dvec3 world(grid.voxelToWorld * glm::dvec4(voxel, 1.0));
            low = glm::min(low, world);
            high = glm::max(high, world);
        }
        for (int a = 0; a < 3; ++a)
            if (options.crop->maxMm[a] <= low[a] || options.crop->minMm[a] >= high[a]) {
                std::ostringstream message;
                message.imbue(std::locale::classic());
                message << "--crop: the box misses the volume along world "
                        << "xyz"[a] << " (the box runs from " << options.crop->minMm[a] << " to "
                        << options.crop->maxMm[a] << " mm, the volume from " << low[a] << " to " << high[a]
                        << " mm); give a box that overlaps the volume";
                throw std::runtime_error(message.str());
            }
        cuts.crop = *options.crop;
    }
    if (options.face)
        cuts.face = *options.face;
    if (options.window)
        cuts.window = *options.window;
    if (const std::string why = invalidReason(cuts); !why.empty())
        throw std::runtime_error("the cuts cannot be rendered: " + why);
    scene.cuts = cuts;
}

} // namespace ves
