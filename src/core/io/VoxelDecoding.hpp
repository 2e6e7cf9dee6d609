#pragma once
// Our own decoder for the voxel data of NIfTI, NRRD and MetaImage files (raw or gzip/zlib), run
// after our header checks: one streaming pass from the file into the caller's typed array, with
// no intermediate copy of the whole volume, byte order swapped as the header says. A stream that
// is truncated, corrupt or too short fails with a message naming the file. Internal to ves_io.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>

#include "core/model/Volume.hpp"

namespace ves::detail {

// Where and how a file stores its voxels (filled in by the header checks).
struct VoxelLayout {
    std::filesystem::path file;   // the file holding the voxel data
    std::uint64_t fileOffset = 0; // bytes of the file before the data (or its compressed stream)
    std::uint64_t streamSkip = 0; // bytes of the decoded stream before the first voxel
    bool compressed = false;      // a gzip or zlib stream (told apart by its header)
    std::uint64_t compressedBytes = std::numeric_limits<std::uint64_t>::max(); // at most this many read
    bool bigEndian = false; // multi-byte values stored most significant byte first
};

// Delivers the `byteCount` voxel bytes of `layout` in order, in chunks of whole `elementBytes`.
// Throws LoadError naming `where` when the data ends early, is corrupt or cannot be read.
void readVoxelBytes(const VoxelLayout& layout, std::uint64_t byteCount, int elementBytes, const std::string& where,
                    const std::function<void(const unsigned char* bytes, std::size_t count)>& sink);

// Calls visit(const T* values, std::size_t n, std::size_t firstIndex) for consecutive runs of the
// `count` voxels of `layout`, T the C++ type of `type`, values in host byte order.
template <typename Visit>
void decodeVoxels(const VoxelLayout& layout, ScalarType type, std::uint64_t count, const std::string& where,
                  Visit&& visit);

} // namespace ves::detail

#include "core/io/VoxelDecoding.inl"
