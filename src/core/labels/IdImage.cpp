#include "core/labels/IdImage.hpp"

#include <stdexcept>

namespace ves {

void validateIdImage(const IdImage& image, const std::string& caller)
{
    if (image.width < 0 || image.height < 0)
        throw std::invalid_argument(caller + ": negative image size " + std::to_string(image.width) + " x " +
                                    std::to_string(image.height));
    if (image.width > kMaxIdImageSide || image.height > kMaxIdImageSide)
        throw std::invalid_argument(caller + ": image size " + std::to_string(image.width) + " x " +
                                    std::to_string(image.height) + " exceeds " + std::to_string(kMaxIdImageSide));
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.segmentIds.size() != pixels || image.foreground.size() != pixels)
        throw std::invalid_argument(caller + ": " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                                    " image needs " + std::to_string(pixels) + " pixels, got " +
                                    std::to_string(image.segmentIds.size()) + " ids and " +
                                    std::to_string(image.foreground.size()) + " foreground flags");
}

} // namespace ves
