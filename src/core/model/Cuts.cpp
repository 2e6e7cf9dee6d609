#include "core/model/Cuts.hpp"

#include <cmath>
#include <sstream>

namespace ves {

std::string toString(CutSide side)
{
    switch (side) {
    case CutSide::FacingCamera:
        return "camera";
    case CutSide::Positive:
        return "positive";
    case CutSide::Negative:
        return "negative";
    }
    return "camera";
}

std::optional<CutSide> cutSideFromString(const std::string& name)
{
    for (CutSide s : {CutSide::FacingCamera, CutSide::Positive, CutSide::Negative})
        if (toString(s) == name)
            return s;
    return std::nullopt;
}

std::string toString(CutFace face)
{
    return face == CutFace::Labels ? "labels" : "ct";
}

std::optional<CutFace> cutFaceFromString(const std::string& name)
{
    if (name == "ct")
        return CutFace::Ct;
    if (name == "labels")
        return CutFace::Labels;
    return std::nullopt;
}

CutPlane CutPlane::alongWorldAxis(int axis, double positionMm, CutSide removes)
{
    CutPlane plane;
    plane.normal = glm::dvec3(0.0);
    plane.normal[axis] = 1.0;
    plane.pointMm[axis] = positionMm;
    plane.removes = removes;
    return plane;
}

int CutPlane::worldAxis() const
{
    for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(normal[a]) - 1.0) < 1e-9 && std::abs(normal[(a + 1) % 3]) < 1e-9 &&
            std::abs(normal[(a + 2) % 3]) < 1e-9)
            return a;
    return -1;
}

double CutPlane::positionMm() const
{
    const int axis = worldAxis();
    return axis >= 0 ? pointMm[axis] : 0.0;
}

namespace {

bool finite(const glm::dvec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

std::string invalidReason(const Cuts& cuts)
{
    std::ostringstream why;
    if (cuts.planes.size() > kMaxCutPlanes) {
        why << cuts.planes.size() << " cut planes; at most " << kMaxCutPlanes << " can be on at once (remove some)";
        return why.str();
    }
    for (std::size_t i = 0; i < cuts.planes.size(); ++i) {
        const CutPlane& p = cuts.planes[i];
        if (!finite(p.pointMm) || !finite(p.normal))
            return "cut plane " + std::to_string(i + 1) + ": its point or normal is not a finite number";
        if (glm::length(p.normal) < 1e-9)
            return "cut plane " + std::to_string(i + 1) + ": its normal has length 0 (give a direction)";
    }
    if (cuts.crop.enabled) {
        if (!finite(cuts.crop.minMm) || !finite(cuts.crop.maxMm))
            return "crop box: a bound is not a finite number";
        for (int a = 0; a < 3; ++a) {
            const char axis = "xyz"[a];
            if (cuts.crop.minMm[a] > cuts.crop.maxMm[a]) {
                why << "crop box: inverted along " << axis << " (" << cuts.crop.minMm[a] << " > " << cuts.crop.maxMm[a]
                    << " mm); give the lower bound first";
                return why.str();
            }
            if (cuts.crop.minMm[a] == cuts.crop.maxMm[a]) {
                why << "crop box: empty along " << axis << " (both bounds " << cuts.crop.minMm[a]
                    << " mm); give a box of some thickness";
                return why.str();
            }
        }
    }
    if (!(cuts.window.widthHu > 0.0) || !std::isfinite(cuts.window.widthHu) || !std::isfinite(cuts.window.levelHu))
        return "cut window: the width must be a finite number above 0 HU";
    return {};
}

std::vector<RemovedHalfSpace> removedHalfSpaces(const Cuts& cuts, const glm::dvec3& cameraMm)
{
    std::vector<RemovedHalfSpace> out;
    for (const CutPlane& p : cuts.planes) {
        const glm::dvec3 n = glm::normalize(p.normal);
        bool removePositive = p.removes != CutSide::Negative;
        if (p.removes == CutSide::FacingCamera)
            removePositive = glm::dot(n, cameraMm - p.pointMm) >= 0.0;
        const glm::dvec3 removed = removePositive ? n : -n;
        out.push_back({removed, glm::dot(removed, p.pointMm)});
    }
    if (cuts.crop.enabled)
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 n(0.0);
            n[a] = 1.0;
            out.push_back({n, cuts.crop.maxMm[a]});   // beyond the upper bound
            out.push_back({-n, -cuts.crop.minMm[a]}); // below the lower bound
        }
    return out;
}

} // namespace ves
