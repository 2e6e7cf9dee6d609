#pragma once
// The embedded default data set (feature D3): a procedural torso with CT-like Hounsfield values,
// partial-volume edges, mild noise and a label map, described by anatomy/phantom.xml.
#include "core/model/Anatomy.hpp"
#include "core/model/Volume.hpp"

namespace ves {

struct PhantomData {
    Volume ct;
    LabelMap labels;
    Anatomy anatomy;
};

// Deterministic for a given voxel size (same seed, same output). voxelMm in [0.5, 8].
PhantomData generatePhantom(double voxelMm = 2.0);

} // namespace ves
