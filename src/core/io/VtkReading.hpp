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

vtkSmartPointer<vtkImageData> runReader(vtkAlgorithm* reader, const std::filesystem::path& path,
                                        const glm::ivec3& expectedDims, Diagnostics& diagnostics);

// Copies the scalars of `image` (any numeric type, one component) as doubles-through-T.
void copyScalars(vtkImageData* image, std::vector<float>& out);
void copyScalars(vtkImageData* image, std::vector<std::int64_t>& out, const std::filesystem::path& path);

} // namespace ves::detail
