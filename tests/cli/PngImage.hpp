#pragma once
// PNG reading for the CLI checks, through libpng's simplified API: the checks compute their
// figures from the pixels with their own arithmetic, not with the code under test.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <png.h>

namespace ves::test {

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb; // rows top first
};

inline Image readPng(const std::string& path)
{
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
        std::fprintf(stderr, "%s: cannot read the PNG (%s)\n", path.c_str(), image.message);
        std::exit(2);
    }
    image.format = PNG_FORMAT_RGB;
    Image out;
    out.width = static_cast<int>(image.width);
    out.height = static_cast<int>(image.height);
    out.rgb.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
        std::fprintf(stderr, "%s: cannot decode the PNG (%s)\n", path.c_str(), image.message);
        std::exit(2);
    }
    return out;
}

} // namespace ves::test
