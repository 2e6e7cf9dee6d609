#include "core/phantom/Phantom.hpp"

// The procedural torso (feature D3). Every structure is an implicit shape (signed distance in mm)
// painted in a fixed order onto a grid that starts as air: a voxel takes the label of the last
// structure that covers its centre, and its HU value is blended towards the structure's HU by the
// fraction of the voxel the structure covers (a smoothstep over one voxel), which gives
// partial-volume edges. World space is RAS: +x patient's right, +y anterior, +z superior; the body
// is centred on the origin, from the pelvis (z = -240) to the base of the neck (z = +240).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Resources.hpp"
#include "core/phantom/PhantomTorso.hpp"
#include "core/util/ParallelFor.hpp"

namespace ves {
namespace {

using namespace phantom;

constexpr float kExtentMm[3] = {360.0f, 260.0f, 480.0f}; // grid size along x, y, z
constexpr float kNoiseSigmaHu = 10.0f;

// Paints every structure, lowest priority first, then adds noise and rounds to int16 values.
void paintSlab(const Grid& grid, const std::vector<Slice>& slices, const Model& model, int k0, int k1,
               std::vector<float>& values, std::vector<std::uint8_t>& labels)
{
    Canvas canvas(grid, slices, k0, k1, values.data(), labels.data());
    paintBodyWall(canvas);
    paintThorax(canvas, model);
    paintAbdomen(canvas, model);
    paintHeartAndVessels(canvas, model);
    paintSkeleton(canvas, model);
    const std::size_t begin = canvas.index(0, 0, k0), end = canvas.index(0, 0, k1);
    for (std::size_t idx = begin; idx < end; ++idx) {
        const float noisy = values[idx] + kNoiseSigmaHu * normalNoise(idx);
        values[idx] = std::clamp(std::round(noisy), -1024.0f, 3071.0f);
    }
}

} // namespace

PhantomData generatePhantom(double voxelMm)
{
    if (std::isnan(voxelMm) || voxelMm <= 0.0)
        throw LoadError("phantom: voxel size " + std::to_string(voxelMm) + " mm is not a positive number");
    voxelMm = std::clamp(voxelMm, 0.5, 8.0);

    Grid grid;
    grid.voxelMm = static_cast<float>(voxelMm);
    int* dims[3] = {&grid.nx, &grid.ny, &grid.nz};
    for (int a = 0; a < 3; ++a) {
        *dims[a] = std::max(1, static_cast<int>(std::ceil(kExtentMm[a] / voxelMm - 1e-6)));
        grid.originMm[a] = -0.5f * static_cast<float>(*dims[a] - 1) * grid.voxelMm;
    }
    std::vector<Slice> slices;
    for (int k = 0; k < grid.nz; ++k)
        slices.push_back(sliceAt(grid.originMm.z + grid.voxelMm * static_cast<float>(k)));
    const Model model = buildModel();

    const std::size_t count =
        static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) * static_cast<std::size_t>(grid.nz);
    std::vector<float> values(count, hu::air);
    std::vector<std::uint8_t> labels(count, Background);
    // Threads over z slabs; every voxel's result is independent of the split, so the output is too.
    parallelFor(0, grid.nz, [&](int k0, int k1) { paintSlab(grid, slices, model, k0, k1, values, labels); });

    PhantomData data;
    data.ct.grid.dims = {grid.nx, grid.ny, grid.nz};
    data.ct.grid.voxelToWorld = glm::dmat4(1.0);
    for (int a = 0; a < 3; ++a) {
        data.ct.grid.voxelToWorld[a][a] = voxelMm;
        data.ct.grid.voxelToWorld[3][a] = -0.5 * static_cast<double>(*dims[a] - 1) * voxelMm; // centred on the origin
    }
    data.ct.sourceType = ScalarType::Int16;
    data.ct.values = std::move(values);

    std::vector<std::int64_t> raw(labels.begin(), labels.end());
    labels = {};
    data.labels = makeLabelMap(data.ct.grid, ScalarType::UInt8, raw, "phantom");

    const std::string_view xml = anatomyResource("phantom.xml");
    if (xml.empty())
        throw LoadError("phantom: anatomy/phantom.xml is not embedded in this build");
    data.anatomy = parseAnatomyXml(xml, "phantom.xml");
    reconcileAnatomyWithLabels(data.anatomy, data.labels);
    return data;
}

} // namespace ves
