#pragma once
// An ID image of a rendered view, as read back for label layout: `width` x `height` pixels, row 0
// at the TOP of the image and y growing downward (screen/Qt convention), row-major (x fastest).
// Pixel (x, y) covers the square [x, x + 1) x [y, y + 1) in full-resolution pixel coordinates.
// A pixel belongs to segment s exactly when foreground is non-zero there and segmentIds equals s;
// foreground pixels with an id nobody asked a label for are unlabelled tissue (they still block
// labels, through the hull, but never get one).
#include <cstdint>
#include <string>
#include <vector>

namespace ves {

struct IdImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint32_t> segmentIds; // width * height, row-major, row 0 = top
    std::vector<std::uint8_t> foreground;  // width * height, non-zero where something was rendered
};

// Throws std::invalid_argument (naming `caller`) when the sizes are negative, larger than
// kMaxIdImageSide, or do not match the vectors. An empty (0 x 0, 0 x h, w x 0) image is valid.
constexpr int kMaxIdImageSide = 32768;
void validateIdImage(const IdImage& image, const std::string& caller);

inline bool inSegment(const IdImage& image, int x, int y, std::uint32_t segment)
{
    const std::size_t i =
        static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x);
    return image.foreground[i] != 0 && image.segmentIds[i] == segment;
}

} // namespace ves
