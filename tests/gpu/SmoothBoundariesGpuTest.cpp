// Smooth label boundaries: a labelled sphere shaded like the real sphere it approximates.
#include <algorithm>
#include <cmath>
#include <iostream>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "GpuTestSupport.hpp"
#include "ReferenceCompare.hpp"
#include "core/model/Scene.hpp"
#include "core/raycast/ReferenceRenderer.hpp"
#include "core/raycast/ShaderVariant.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

using namespace ves;

TEST(SmoothBoundaries, ShadeALabelledSphereLikeTheRealSphere)
{
    context();
    // A sphere of label 1 in a uniform CT: only the label map has edges. Without smooth
    // boundaries the voxel staircase decides the outline and there is no surface normal at all;
    // with them the image must come close to an analytically shaded sphere.
    const double voxelMm = 3.0, radiusVoxels = 9.0;
    Volume ct;
    ct.grid.dims = {24, 24, 24};
    ct.grid.voxelToWorld = glm::dmat4(voxelMm);
    ct.grid.voxelToWorld[3][3] = 1.0;
    ct.values.assign(ct.grid.voxelCount(), 40.0f);
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    for (int k = 0; k < 24; ++k)
        for (int j = 0; j < 24; ++j)
            for (int i = 0; i < 24; ++i)
                raw[ct.index(i, j, k)] = glm::length(glm::dvec3(i, j, k) - 11.5) < radiusVoxels ? 1 : 0;
    const LabelMap labels = makeLabelMap(ct.grid, ScalarType::UInt8, raw, "sphere");
    Anatomy anatomy;
    Scene scene = Scene::forData(&labels, anatomy);
    scene.segments[0].visibility = SegmentVisibility::Hidden;
    scene.segments[1].opacityPerMm = 1.0;
    scene.segments[1].color = {0.8f, 0.8f, 0.8f};
    scene.settings.jitter = false;
    scene.settings.samplesPerVoxel = 4.0;
    scene.settings.specular = 0.0;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    scene.camera = viewCamera(ct.grid, StandardView::Anterior);
    scene.camera.orbit({1, 1, 0}, 20.0); // oblique, so that voxel faces do not line up with the view
    VolumeRenderer renderer;
    renderer.setData(ct, &labels);
    const int size = 96;
    OffscreenTarget target(size, size);
    // The ideal: a perfect sphere of the same radius, headlight diffuse shading.
    const glm::dvec3 sphereCentre = ct.grid.worldOf(glm::dvec3(11.5));
    const double sphereRadiusMm = radiusVoxels * voxelMm;
    const glm::dmat4 view = scene.camera.viewMatrix();
    const glm::dmat4 projection = scene.camera.projectionMatrix(1.0, renderer.radiusMm());
    const auto ideal = [&](int x, int y, double& value) {
        const glm::dvec4 viewport(0, 0, size, size);
        const glm::dvec3 nearPoint = glm::unProject(glm::dvec3(x + 0.5, y + 0.5, 0.0), view, projection, viewport);
        const glm::dvec3 farPoint = glm::unProject(glm::dvec3(x + 0.5, y + 0.5, 1.0), view, projection, viewport);
        const glm::dvec3 d = glm::normalize(farPoint - nearPoint);
        const glm::dvec3 oc = nearPoint - sphereCentre;
        const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - sphereRadiusMm * sphereRadiusMm;
        if (b * b - c < 0.0)
            return false;
        const glm::dvec3 hit = nearPoint + d * (-b - std::sqrt(b * b - c));
        const double nDotV = std::max(0.0, glm::dot(glm::normalize(hit - sphereCentre), -d));
        value = 0.8 * (scene.settings.ambient + scene.settings.diffuse * nDotV);
        return true;
    };
    const auto error = [&](bool smooth) {
        scene.settings.smoothBoundaries = smooth;
        renderer.render(scene, target.target());
        EXPECT_EQ(renderer.lastVariant().has(kSmoothBoundaries), smooth);
        const auto px = target.readPixels(); // top row first
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                double value = 0.0;
                const bool inside = ideal(x, y, value);
                const double got = px[(static_cast<std::size_t>(size - 1 - y) * size + x) * 4] / 255.0;
                sum += std::abs(got - (inside ? value : 0.0));
                ++n;
            }
        return sum / n;
    };
    const double staircase = error(false);
    const double smooth = error(true);
    std::cout << "[smooth boundaries] mean error: staircase " << staircase << ", smooth " << smooth << "\n";
    EXPECT_LT(smooth, 0.7 * staircase) << "mean error against the ideal sphere: staircase " << staircase << ", smooth "
                                       << smooth;
}

// Structures on the volume's x faces, seen edge-on from either side, against the CPU reference. A
// sample within half a voxel of the x = 0 face has both x corners at voxel 0 (clamped, as a 3D
// texture's edge), where the compact texel of voxel 0 also holds voxel 1: the shader must not blend
// that one in. Thin slabs of two labels on the two faces, the rest hidden, shaded.
TEST(SmoothBoundaries, StructuresOnTheVolumesFacesMatchTheReference)
{
    context();
    Volume ct;
    ct.grid.dims = {12, 10, 9};
    ct.grid.voxelToWorld = glm::dmat4(2.0);
    ct.grid.voxelToWorld[3][3] = 1.0;
    ct.values.assign(ct.grid.voxelCount(), 40.0f);
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    for (int k = 0; k < 9; ++k)
        for (int j = 0; j < 10; ++j) {
            raw[ct.index(0, j, k)] = 1;  // one voxel thin on the low face
            raw[ct.index(11, j, k)] = 2; // and on the high face, its neighbour inside as well
            raw[ct.index(10, j, k)] = 2;
        }
    const LabelMap labels = makeLabelMap(ct.grid, ScalarType::UInt8, raw, "face slabs");
    Scene scene = Scene::forData(&labels, Anatomy{});
    scene.segments[0].visibility = SegmentVisibility::Hidden;
    scene.segments[1].opacityPerMm = 0.4;
    scene.segments[1].color = {0.9f, 0.2f, 0.1f};
    scene.segments[2].opacityPerMm = 0.4;
    scene.segments[2].color = {0.1f, 0.7f, 0.9f};
    scene.settings.jitter = false;
    scene.settings.smoothBoundaries = true;
    scene.settings.background = {0.0f, 0.0f, 0.0f};
    VolumeRenderer renderer;
    renderer.setData(ct, &labels);
    for (const StandardView view : {StandardView::Left, StandardView::Right}) {
        scene.camera = viewCamera(ct.grid, view);
        scene.camera.orbit({0, 0, 1}, 25.0); // oblique: the faces and the slabs' edges both in view
        const int size = 48;
        OffscreenTarget target(size, size);
        renderer.render(scene, target.target());
        ASSERT_TRUE(renderer.lastVariant().has(kSmoothBoundaries));
        const test::ReferenceError e = test::compareWithReference(
            target.readPixels(), renderReference(ct, &labels, scene, size, size, renderer.lastVariant()));
        std::cout << "[smooth boundaries] faces, " << toString(view) << ": mean " << e.mean << "/255, p99 "
                  << e.percentile << "/255\n";
        EXPECT_LE(e.mean, 0.45) << toString(view);
        EXPECT_LE(e.percentile, 2.0) << toString(view);
    }
}
