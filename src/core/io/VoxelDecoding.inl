// Template part of VoxelDecoding.hpp.
#include <cstring>
#include <vector>

namespace ves::detail {

template <typename T> void swapInPlace(T* values, std::size_t n)
{
    for (std::size_t i = 0; i < n; ++i) {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, values + i, sizeof(T));
        for (std::size_t b = 0; b < sizeof(T) / 2; ++b)
            std::swap(bytes[b], bytes[sizeof(T) - 1 - b]);
        std::memcpy(values + i, bytes, sizeof(T));
    }
}

template <typename T, typename Visit>
void decodeTyped(const VoxelLayout& layout, std::uint64_t count, const std::string& where, Visit& visit)
{
    std::vector<T> run;
    std::size_t next = 0;
    readVoxelBytes(layout, count * sizeof(T), sizeof(T), where, [&](const unsigned char* bytes, std::size_t n) {
        const std::size_t values = n / sizeof(T);
        run.resize(values);
        std::memcpy(run.data(), bytes, values * sizeof(T));
        if (layout.bigEndian && sizeof(T) > 1)
            swapInPlace(run.data(), values);
        visit(static_cast<const T*>(run.data()), values, next);
        next += values;
    });
}

template <typename Visit>
void decodeVoxels(const VoxelLayout& layout, ScalarType type, std::uint64_t count, const std::string& where,
                  Visit&& visit)
{
    switch (type) {
    case ScalarType::Int8:
        return decodeTyped<std::int8_t>(layout, count, where, visit);
    case ScalarType::UInt8:
        return decodeTyped<std::uint8_t>(layout, count, where, visit);
    case ScalarType::Int16:
        return decodeTyped<std::int16_t>(layout, count, where, visit);
    case ScalarType::UInt16:
        return decodeTyped<std::uint16_t>(layout, count, where, visit);
    case ScalarType::Int32:
        return decodeTyped<std::int32_t>(layout, count, where, visit);
    case ScalarType::UInt32:
        return decodeTyped<std::uint32_t>(layout, count, where, visit);
    case ScalarType::Int64:
        return decodeTyped<std::int64_t>(layout, count, where, visit);
    case ScalarType::UInt64:
        return decodeTyped<std::uint64_t>(layout, count, where, visit);
    case ScalarType::Float32:
        return decodeTyped<float>(layout, count, where, visit);
    case ScalarType::Float64:
        return decodeTyped<double>(layout, count, where, visit);
    }
}

} // namespace ves::detail
