// Step-size invariance (an oracle of its own, see OracleSupport.hpp): the converged image
// does not depend on the step, and the exact opacity correction keeps the total opacity at coarse
// steps, on the phantom and the real CT.
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../unit/TestUtil.hpp"
#include "GpuTestSupport.hpp"
#include "OracleSupport.hpp"
#include "core/io/Dataset.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ImageMetrics.hpp"
#include "core/raycast/TfTable.hpp"
#include "render/VolumeRenderer.hpp"

using namespace ves;
using namespace ves::test;

namespace {

void expectStepInvariance(const Volume& ct, const LabelMap* labels, Scene scene, const std::string& name)
{
    VolumeRenderer renderer;
    renderer.setData(ct, labels);
    scene.settings.jitter = false;
    scene.settings.ertThreshold = 1.0;
    scene.settings.emptySpaceSkipping = false;
    const int width = 64, height = 64;
    scene.settings.samplesPerVoxel = 16.0;
    const auto at16 = renderImage(renderer, scene, width, height);
    scene.settings.samplesPerVoxel = 32.0;
    const auto at32 = renderImage(renderer, scene, width, height);
    const double psnr = compareImages(at16, at32, width, height).psnrDb;
    std::cout << "[step invariance] " << name << ": 16 against 32 samples per voxel " << psnr << " dB\n";
    EXPECT_GE(psnr, 45.0) << name;

    // Mean opacity over the body at 0.5, 1 and 2 samples per voxel: white, unshaded, on black, so
    // a pixel's value is its accumulated opacity.
    for (SegmentState& seg : scene.segments)
        seg.color = {1.0f, 1.0f, 1.0f};
    scene.globalTf.color = {{kTfMinHu, {1.0f, 1.0f, 1.0f}}, {kTfMaxHu, {1.0f, 1.0f, 1.0f}}};
    scene.settings.shading = ShadingMode::None;
    scene.settings.silhouetteDarkening = 0.0;
    scene.settings.composition = CompositionMode::FrontToBack;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    std::vector<std::vector<std::uint8_t>> images;
    for (const double spv : {0.5, 1.0, 2.0}) {
        scene.settings.samplesPerVoxel = spv;
        images.push_back(renderImage(renderer, scene, width, height));
    }
    std::vector<double> means(images.size(), 0.0);
    int body = 0;
    for (std::size_t p = 0; p < images[2].size(); p += 4) {
        if (images[2][p] < 26) // the body: at least 0.1 opacity at the finest of the three steps
            continue;
        ++body;
        for (std::size_t i = 0; i < images.size(); ++i)
            means[i] += images[i][p] / 255.0;
    }
    ASSERT_GT(body, 200) << name;
    for (std::size_t i = 0; i < images.size(); ++i)
        means[i] /= body;
    std::cout << "[step invariance] " << name << ": mean opacity over " << body << " body pixels at 0.5, 1, 2 samples "
              << "per voxel: " << means[0] << ", " << means[1] << ", " << means[2] << "\n";
    EXPECT_NEAR(means[0] / means[2], 1.0, 0.005) << name << ": 0.5 against 2 samples per voxel";
    EXPECT_NEAR(means[1] / means[2], 1.0, 0.005) << name << ": 1 against 2 samples per voxel";
}

} // namespace

TEST(StepInvariance, PhantomConvergesAndKeepsItsOpacity)
{
    context();
    PhantomData phantom = generatePhantom(2.0);
    Scene scene = Scene::forData(&phantom.labels, phantom.anatomy);
    scene.camera = viewCamera(phantom.ct.grid, StandardView::Anterior);
    expectStepInvariance(phantom.ct, &phantom.labels, scene, "phantom 2 mm");
}

TEST(StepInvariance, RealCtConvergesAndKeepsItsOpacity)
{
    const auto dir = ves::test::realDataDir();
    if (!std::filesystem::exists(dir / "ct.nii.gz"))
        GTEST_SKIP() << "real data not found at " << dir << " (the real data set is optional)";
    context();
    Diagnostics d;
    const Dataset data = loadDataset(ves::test::realCtSpec(), d);
    Scene scene = makeInitialScene(data);
    scene.camera = viewCamera(data.ct.grid, StandardView::Anterior);
    expectStepInvariance(data.ct, data.labels ? &*data.labels : nullptr, scene, "totalseg-abdomen");
}
