#pragma once
// Two nested boxes: segment 1 (outer shell, label 3) and segment 2 (inner core, label 7), seen
// from the front. The scene of the shader-variant unit tests and of several GPU tests.
#include <cstdint>
#include <vector>

#include "../ViewCamera.hpp"
#include "core/model/Anatomy.hpp"
#include "core/model/Scene.hpp"
#include "core/model/Volume.hpp"

namespace ves::test {

struct Nested {
    Volume ct;
    LabelMap labels;
    Scene scene;
};

inline Nested nestedBoxes()
{
    Nested n;
    n.ct.grid.dims = {20, 20, 20};
    n.ct.values.resize(n.ct.grid.voxelCount());
    std::vector<std::int64_t> raw(n.ct.grid.voxelCount());
    for (int k = 0; k < 20; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 20; ++i) {
                const bool inner = i >= 6 && i < 14 && j >= 6 && j < 14 && k >= 6 && k < 14;
                const bool outer = i >= 2 && i < 18 && j >= 2 && j < 18 && k >= 2 && k < 18;
                raw[n.ct.index(i, j, k)] = inner ? 7 : outer ? 3 : 0;
                n.ct.values[n.ct.index(i, j, k)] = inner ? 300.0f : outer ? 40.0f : -1000.0f;
            }
    n.labels = makeLabelMap(n.ct.grid, ScalarType::UInt8, raw, "nested");
    Anatomy anatomy;
    n.scene = Scene::forData(&n.labels, anatomy);
    n.scene.segments[0].visibility = SegmentVisibility::Hidden;
    n.scene.camera = viewCamera(n.ct.grid, StandardView::Anterior);
    return n;
}

} // namespace ves::test
