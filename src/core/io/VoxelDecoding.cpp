#include "core/io/VoxelDecoding.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include <zlib.h>

#include "core/Error.hpp"

namespace ves::detail {

namespace {

constexpr std::size_t kChunkBytes = std::size_t(1) << 20;

[[noreturn]] void fail(const std::string& where, const std::string& problem)
{
    throw LoadError(where + ": " + problem);
}

// Hands the sink whole elements only: a partial element waits in `carry` for the next chunk.
class ElementChunker {
public:
    ElementChunker(int elementBytes, const std::function<void(const unsigned char*, std::size_t)>& sink)
        : m_elementBytes(static_cast<std::size_t>(elementBytes)), m_sink(sink)
    {
    }
    void push(const unsigned char* bytes, std::size_t n)
    {
        if (!m_carry.empty()) {
            const std::size_t take = std::min(n, m_elementBytes - m_carry.size());
            m_carry.insert(m_carry.end(), bytes, bytes + take);
            bytes += take;
            n -= take;
            if (m_carry.size() < m_elementBytes)
                return;
            m_sink(m_carry.data(), m_carry.size());
            m_carry.clear();
        }
        const std::size_t whole = n - n % m_elementBytes;
        if (whole > 0)
            m_sink(bytes, whole);
        m_carry.assign(bytes + whole, bytes + n);
    }

private:
    std::size_t m_elementBytes;
    const std::function<void(const unsigned char*, std::size_t)>& m_sink;
    std::vector<unsigned char> m_carry;
};

void readRawBytes(const VoxelLayout& layout, std::uint64_t byteCount, ElementChunker& out, const std::string& where)
{
    std::ifstream in(layout.file, std::ios::binary);
    if (!in)
        fail(where, "cannot open " + layout.file.string() + " to read the voxel data");
    in.seekg(static_cast<std::streamoff>(layout.fileOffset + layout.streamSkip));
    std::vector<unsigned char> buffer(kChunkBytes);
    std::uint64_t done = 0;
    while (done < byteCount) {
        const auto want = static_cast<std::streamsize>(std::min<std::uint64_t>(buffer.size(), byteCount - done));
        in.read(reinterpret_cast<char*>(buffer.data()), want);
        const auto got = static_cast<std::uint64_t>(in.gcount());
        if (got == 0)
            fail(where, "the voxel data is truncated: " + std::to_string(done) + " of " + std::to_string(byteCount) +
                            " bytes present");
        out.push(buffer.data(), static_cast<std::size_t>(got));
        done += got;
    }
}

void inflateBytes(const VoxelLayout& layout, std::uint64_t byteCount, ElementChunker& out, const std::string& where)
{
    std::ifstream in(layout.file, std::ios::binary);
    if (!in)
        fail(where, "cannot open " + layout.file.string() + " to read the voxel data");
    in.seekg(static_cast<std::streamoff>(layout.fileOffset));
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) // 15 + 32: zlib or gzip header, detected
        fail(where, "cannot initialize zlib to decompress the voxel data");
    struct End {
        z_stream& z;
        ~End() { inflateEnd(&z); }
    } end{z};
    std::vector<unsigned char> input(kChunkBytes), output(kChunkBytes);
    std::uint64_t remainingInput = layout.compressedBytes, skip = layout.streamSkip, produced = 0;
    const std::string expected = " of the " + std::to_string(byteCount) + " bytes the header calls for";
    while (produced < byteCount) {
        if (z.avail_in == 0) {
            const auto want = static_cast<std::streamsize>(std::min<std::uint64_t>(remainingInput, input.size()));
            in.read(reinterpret_cast<char*>(input.data()), want);
            const auto got = static_cast<std::uint64_t>(in.gcount());
            if (got == 0)
                fail(where,
                     "the compressed voxel data is truncated: it ends after " + std::to_string(produced) + expected);
            remainingInput -= got;
            z.next_in = input.data();
            z.avail_in = static_cast<uInt>(got);
        }
        z.next_out = output.data();
        z.avail_out = static_cast<uInt>(output.size());
        const int status = inflate(&z, Z_NO_FLUSH);
        if (status == Z_NEED_DICT)
            fail(where, "the compressed voxel data asks for a preset zlib dictionary, which no volume format uses; "
                        "the data is corrupt");
        if (status == Z_DATA_ERROR || status == Z_MEM_ERROR || status == Z_STREAM_ERROR)
            fail(where,
                 "the compressed voxel data is corrupt (zlib: " + std::string(z.msg ? z.msg : "data error") + ")");
        std::size_t n = output.size() - z.avail_out;
        const unsigned char* bytes = output.data();
        const std::size_t skipped = static_cast<std::size_t>(std::min<std::uint64_t>(skip, n));
        skip -= skipped;
        bytes += skipped;
        n -= skipped;
        n = static_cast<std::size_t>(std::min<std::uint64_t>(n, byteCount - produced));
        if (n > 0)
            out.push(bytes, n);
        produced += n;
        if (status == Z_STREAM_END && produced < byteCount) {
            // gzip allows several members one after another (pigz, appended files).
            if (z.avail_in == 0 && in.peek() == std::char_traits<char>::eof())
                fail(where, "the compressed voxel data holds " + std::to_string(produced) + expected);
            if (inflateReset(&z) != Z_OK)
                fail(where, "cannot restart zlib on the next gzip member of the voxel data");
        }
    }
}

} // namespace

void readVoxelBytes(const VoxelLayout& layout, std::uint64_t byteCount, int elementBytes, const std::string& where,
                    const std::function<void(const unsigned char* bytes, std::size_t count)>& sink)
{
    ElementChunker chunker(elementBytes, sink);
    if (layout.compressed)
        inflateBytes(layout, byteCount, chunker, where);
    else
        readRawBytes(layout, byteCount, chunker, where);
}

} // namespace ves::detail
