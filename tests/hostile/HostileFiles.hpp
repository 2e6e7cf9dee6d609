#pragma once
// Writers of hand-made (broken) files shared by the hostile-input catalogue and the unit tests:
// raw NIfTI-1 headers whose fields a test corrupts, and DICOM slices written with GDCM.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ves::hostile {

// A minimal NIfTI-1 header (int16 data by default, unit spacing, vox_offset 352).
struct NiftiBytes {
    std::vector<char> bytes = std::vector<char>(352, 0);
    template <typename T> void set(std::size_t offset, T value)
    {
        std::memcpy(bytes.data() + offset, &value, sizeof(T));
    }
    explicit NiftiBytes(glm::ivec3 dims, std::int16_t datatype = 4, std::int16_t bitpix = 16);
    // The header followed by `dataBytes` zero bytes.
    void write(const std::filesystem::path& path, std::size_t dataBytes) const;
};

// Writes one 12 x 8 (or columns x 8) int16 CT slice whose first pixel lies at LPS (xyMm, zMm) and
// whose stored values are 100 * slice + column, with rescale intercept -1024 and Instance Number
// slice + 1; rowDir (Image Orientation (Patient), 6 direction cosines) defaults to axial. Pixel
// spacing 0.9 mm between rows, 0.7 mm between columns. Throws std::runtime_error when GDCM cannot
// write it.
void writeDicomSlice(const std::filesystem::path& path, double zMm, int slice, const std::string& seriesUid,
                     unsigned columns = 12, const double* rowDir = nullptr, glm::dvec2 xyMm = {-20.0, 30.0});

// Writes an Enhanced CT Image Storage file (SOP class 1.2.840.10008.5.1.4.1.1.2.1): `frames` 12 x 8
// int16 frames in one file, Number of Frames `frames`, the geometry in functional groups as GDCM
// writes them. Throws std::runtime_error when GDCM cannot write it.
void writeEnhancedCt(const std::filesystem::path& path, unsigned frames);

// Writes a DICOMDIR (Media Storage Directory Storage) at `path` with an empty directory record
// sequence: the index a disc carries beside its PT*/ST*/SE* folders. Throws std::runtime_error when
// GDCM cannot write it.
void writeDicomDir(const std::filesystem::path& path);

// Rewrites one field of the DICOM file at `path` (e.g. one writeDicomSlice wrote): `value` as the raw
// bytes of the field under the VR named by `vr` ("US", "IS", "UI", ...), or the field removed when
// `vr` is empty. Throws std::runtime_error when GDCM cannot read or write the file.
void editDicomField(const std::filesystem::path& path, std::uint16_t group, std::uint16_t element,
                    const std::string& vr, const std::string& value = {});
// The two little-endian bytes of a US value, for editDicomField.
std::string usBytes(std::uint16_t value);

void writeBytes(const std::filesystem::path& path, const std::string& bytes);

// Writes a raw little-endian uint16 NRRD label map on the grid `voxelToWorld` (RAS; written in
// LPS, as 3D Slicer writes), with `keyValues` ("Segment0_Name:=liver") in its header. With
// `layers` > 1 it is a 4D NRRD whose first (list) axis holds `layers` copies of `values`, as 3D
// Slicer stores overlapping segments. The first axis needs more than 9 voxels (VtkReading).
void writeNrrdLabels(const std::filesystem::path& path, glm::ivec3 dims, const glm::dmat4& voxelToWorld,
                     const std::vector<std::uint16_t>& values, const std::vector<std::string>& keyValues = {},
                     int layers = 1);

} // namespace ves::hostile
