#pragma once
// Running a VTK reader safely (docs/RELIABILITY.md, "A reader that crashes anyway"): exceptions caught, ErrorEvent and
// WarningEvent observed, the output checked against what our header validation promised.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "core/Error.hpp"
#include "core/model/Volume.hpp"

class vtkAlgorithm;

namespace ves::detail {

// Runs `reader` and checks its image against what our header check expects: `expectedDims`
// points with one scalar each, or with `cellData`, that many cells (the image then has one point
// more along each axis of more than one cell): the result is then an image of `expectedDims`
// points holding the cell values, one voxel per cell.
vtkSmartPointer<vtkImageData> runReader(vtkAlgorithm* reader, const std::filesystem::path& path,
                                        const glm::ivec3& expectedDims, Diagnostics& diagnostics,
                                        bool cellData = false);

// Copies the scalars of `image` (any numeric type, one component) as doubles-through-T.
void copyScalars(vtkImageData* image, std::vector<float>& out);
void copyScalars(vtkImageData* image, std::vector<std::int64_t>& out, const std::filesystem::path& path);

} // namespace ves::detail
