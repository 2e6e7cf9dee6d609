// VTK XML image data header check (.vti): the XML nesting depth, extent, spacing, origin,
// direction, array type and the appended (raw, base64 or zlib-compressed) data.
#include "core/io/HeaderChecks.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>

namespace ves::detail {

namespace fs = std::filesystem;

namespace {

// Reads `count` bytes of appended data from `at`: raw, or base64 skipping white space. Returns
// fewer when the file ends first.
std::string readAppendedBytes(const std::string& text, const fs::path& path, std::uint64_t at, std::size_t count,
                              bool base64)
{
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(at));
    std::string out;
    if (!base64) {
        out.resize(count);
        in.read(out.data(), static_cast<std::streamsize>(count));
        out.resize(static_cast<std::size_t>(in.gcount()));
        return out;
    }
    (void)text;
    static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::uint32_t bits = 0;
    int nbits = 0;
    char c = 0;
    while (out.size() < count && in.get(c)) {
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
            continue;
        const auto v = alphabet.find(c);
        if (v == std::string::npos)
            break; // '=' padding or the end of the section
        bits = (bits << 6) | static_cast<std::uint32_t>(v);
        nbits += 6;
        if (nbits >= 8) {
            nbits -= 8;
            out += static_cast<char>((bits >> nbits) & 0xff);
        }
    }
    return out;
}

// The block header VTK's zlib compressor writes before an array: block count, block size, last
// block size, then each block's compressed size (integers of `wordBytes`). VTK allocates what it
// claims before reading (found by fuzz.volume: a forged header made it allocate 1.2 GB for a
// file of 700 bytes), so every size must fit the voxels and the file.
void checkCompressedBlocks(const fs::path& path, const std::string& text, std::uint64_t at, std::uint64_t wordBytes,
                           bool base64, std::uint64_t expectedBytes)
{
    const auto word = [&](const std::string& bytes, std::size_t i) {
        std::uint64_t v = 0;
        std::memcpy(&v, bytes.data() + i * wordBytes, static_cast<std::size_t>(wordBytes));
        return v;
    };
    const std::string head = readAppendedBytes(text, path, at, static_cast<std::size_t>(3 * wordBytes), base64);
    if (head.size() < 3 * wordBytes)
        fail(path, "the compressed voxel data is truncated (no complete block header)");
    const std::uint64_t blocks = word(head, 0), blockSize = word(head, 1), lastSize = word(head, 2);
    const std::uint64_t fileBytes = fileSize(path);
    if (blocks == 0 || blocks > expectedBytes + 1 || blockSize == 0 || blockSize > expectedBytes + (1u << 16) ||
        lastSize > blockSize)
        fail(path, "the compressed voxel data has an invalid block header (" + std::to_string(blocks) + " blocks of " +
                       std::to_string(blockSize) + " bytes for " + std::to_string(expectedBytes) + " bytes of voxels)");
    if (blocks * wordBytes > fileBytes)
        fail(path, "the compressed voxel data is truncated (the block header lists more blocks than fit the file)");
    const std::string all =
        readAppendedBytes(text, path, at, static_cast<std::size_t>((3 + blocks) * wordBytes), base64);
    if (all.size() < (3 + blocks) * wordBytes)
        fail(path, "the compressed voxel data is truncated (the block header is cut off)");
    for (std::uint64_t b = 0; b < blocks; ++b)
        if (word(all, static_cast<std::size_t>(3 + b)) > fileBytes)
            fail(path, "block " + std::to_string(b) + " of the compressed voxel data claims " +
                           std::to_string(word(all, static_cast<std::size_t>(3 + b))) +
                           " bytes, more than the file holds; the file is corrupt");
}

} // namespace

ValidatedHeader validateVti(const fs::path& path, const LoadLimits& limits)
{
    requireReadableFile(path);
    std::ifstream in(path, std::ios::binary);
    std::string text(static_cast<std::size_t>(std::min<std::uint64_t>(fileSize(path), 1u << 20)), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    const auto appended = text.find("<AppendedData");
    const std::string header = text.substr(0, appended);
    if (header.find("<VTKFile") == std::string::npos || header.find("ImageData") == std::string::npos)
        fail(path, "not a VTK XML image file (no <VTKFile type=\"ImageData\">)");
    // Element depth: VTK's parser recurses per level, so bound it ourselves.
    int depth = 0, maxDepth = 0;
    for (std::size_t i = 0; i + 1 < header.size(); ++i) {
        if (header[i] != '<')
            continue;
        const char next = header[i + 1];
        if (next == '/')
            --depth;
        else if (next != '?' && next != '!') {
            const auto close = header.find('>', i);
            if (close != std::string::npos && header[close - 1] != '/')
                maxDepth = std::max(maxDepth, ++depth);
        }
    }
    if (maxDepth > 32)
        fail(path, "XML elements are nested " + std::to_string(maxDepth) + " levels deep; a VTK image needs 5");
    const auto attribute = [&](const std::string& tag, const std::string& name) -> std::string {
        const auto t = header.find("<" + tag);
        if (t == std::string::npos)
            return {};
        const auto end = header.find('>', t);
        const std::string element = header.substr(t, end - t);
        const auto a = element.find(" " + name + "=\"");
        if (a == std::string::npos)
            return {};
        const auto start = a + name.size() + 3;
        return element.substr(start, element.find('"', start) - start);
    };
    bool ok = false;
    const auto extent = parseNumbers<long long>(attribute("ImageData", "WholeExtent"), ok);
    if (!ok || extent.size() != 6)
        fail(path, "<ImageData> has no valid WholeExtent");
    glm::ivec3 dims;
    for (int a = 0; a < 3; ++a) {
        const long long d = extent[static_cast<std::size_t>(2 * a + 1)] - extent[static_cast<std::size_t>(2 * a)] + 1;
        dims[a] = (d > 0 && d < (1 << 30)) ? static_cast<int>(d) : 0;
    }
    ValidatedHeader out;
    // Values on cells (<CellData> holds the first array): one voxel per cell, centred in it.
    const auto cellStart = header.find("<CellData"), firstArray = header.find("<DataArray");
    out.vtiCellData = cellStart != std::string::npos && firstArray != std::string::npos && firstArray > cellStart &&
                      firstArray < header.find("</CellData", cellStart);
    const glm::ivec3 pointDims = dims;
    if (out.vtiCellData)
        for (int a = 0; a < 3; ++a)
            dims[a] = pointDims[a] > 1 ? pointDims[a] - 1 : pointDims[a];
    out.grid.dims = dims;
    checkedVoxelCount(dims, limits, path.string());
    const auto spacingV = parseNumbers<double>(attribute("ImageData", "Spacing"), ok);
    const auto originV = parseNumbers<double>(attribute("ImageData", "Origin"), ok);
    const auto directionV = parseNumbers<double>(attribute("ImageData", "Direction"), ok);
    glm::dvec3 spacing(1.0), origin(0.0);
    if (spacingV.size() == 3)
        spacing = {spacingV[0], spacingV[1], spacingV[2]};
    if (originV.size() == 3)
        origin = {originV[0], originV[1], originV[2]};
    if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0))
        fail(path, "Spacing must be three positive numbers");
    std::array<glm::dvec3, 3> axes{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
    if (directionV.size() == 9) // row-major direction matrix: columns are the axes
        for (int a = 0; a < 3; ++a)
            axes[static_cast<std::size_t>(a)] = {directionV[static_cast<std::size_t>(a)],
                                                 directionV[static_cast<std::size_t>(3 + a)],
                                                 directionV[static_cast<std::size_t>(6 + a)]};
    // The first voxel sits at origin + extent minimum * spacing along the axes.
    glm::dvec3 first = origin;
    for (int a = 0; a < 3; ++a)
        first += axes[static_cast<std::size_t>(a)] *
                 (spacing[a] * static_cast<double>(extent[static_cast<std::size_t>(2 * a)]));
    for (int a = 0; a < 3; ++a) {
        axes[static_cast<std::size_t>(a)] *= spacing[a];
        if (out.vtiCellData && pointDims[a] > 1)
            first += 0.5 * axes[static_cast<std::size_t>(a)]; // the first cell's centre
    }
    // VTK images carry no patient-space convention; we take them as RAS, like NIfTI.
    out.grid.voxelToWorld = gridMatrix(first, axes);
    checkMatrix(path, out.grid.voxelToWorld);
    const std::string type = attribute("DataArray", "type");
    if (type.empty())
        fail(path, "no <DataArray> with the voxel values");
    out.type = scalarFromName(type, ok);
    if (!ok)
        fail(path, "DataArray type '" + type + "' is not supported");
    out.bytesPerVoxel = bytesOf(out.type);
    const std::string components = attribute("DataArray", "NumberOfComponents");
    if (!components.empty() && components != "1")
        fail(path, "the voxel array has " + components + " components; only scalar volumes are supported");
    const std::string format = attribute("DataArray", "format");
    if (format != "ascii" && format != "binary" && format != "appended")
        fail(path, "DataArray format '" + format +
                       "' is not one of ascii, binary or appended (the file is damaged or not written by VTK)");
    if (format == "appended") {
        if (appended == std::string::npos)
            fail(path, "the data is declared as appended but there is no <AppendedData> section");
        const auto offsetV = parseNumbers<long long>(attribute("DataArray", "offset"), ok);
        const auto underscore = text.find('_', appended);
        const std::uint64_t headerSize = attribute("VTKFile", "header_type") == "UInt64" ? 8 : 4;
        if (offsetV.size() != 1 || offsetV[0] < 0 || underscore == std::string::npos)
            fail(path, "appended data offset is invalid");
        const std::uint64_t blockStart = underscore + 1 + static_cast<std::uint64_t>(offsetV[0]);
        if (fileSize(path) < blockStart + headerSize)
            fail(path, "the appended voxel data is truncated (the file ends before the data block)");
        const std::uint64_t expectedBytes = static_cast<std::uint64_t>(dims.x) * dims.y * dims.z * out.bytesPerVoxel;
        // <AppendedData> lies beyond `header`, where attribute() looks.
        const std::string appendedTag = text.substr(appended, text.find('>', appended) - appended);
        const bool base64 = appendedTag.find("encoding=\"base64\"") != std::string::npos;
        if (!attribute("VTKFile", "compressor").empty())
            checkCompressedBlocks(path, text, blockStart, headerSize, base64, expectedBytes);
        if (attribute("VTKFile", "compressor").empty() && appendedTag.find("encoding=\"raw\"") != std::string::npos) {
            std::ifstream data(path, std::ios::binary);
            data.seekg(static_cast<std::streamoff>(blockStart));
            std::uint64_t byteCount = 0;
            data.read(reinterpret_cast<char*>(&byteCount), static_cast<std::streamsize>(headerSize));
            const std::uint64_t expected = static_cast<std::uint64_t>(dims.x) * dims.y * dims.z * out.bytesPerVoxel;
            if (byteCount < expected || fileSize(path) < blockStart + headerSize + expected)
                fail(path, "the appended voxel data is truncated: " +
                               std::to_string(fileSize(path) - std::min(fileSize(path), blockStart + headerSize)) +
                               " of " + std::to_string(expected) + " bytes present");
        }
    }
    return out;
}

} // namespace ves::detail
