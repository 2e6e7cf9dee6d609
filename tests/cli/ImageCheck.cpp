// ves_cli_image_check FILE.png WIDTH HEIGHT: what a student would see in a rendered phantom, from
// the pixels alone: the PNG has the requested size, the body covers between 10 % and 95 % of it
// (pixels far from the background colour, taken at the top-left corner), and it is shaded, not
// flat (at least 64 distinct colours); no pixel of the body is pure black (a NaN or an
// over-darkened sample). Prints the figures; exit status 1 when one fails.
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "PngImage.hpp"

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: ves_cli_image_check FILE.png WIDTH HEIGHT\n");
        return 2;
    }
    const ves::test::Image image = ves::test::readPng(argv[1]);
    const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
    bool ok = true;
    if (image.width != width || image.height != height) {
        std::printf("size %dx%d, expected %dx%d\n", image.width, image.height, width, height);
        ok = false;
    }
    const unsigned char* background = image.rgb.data();
    std::size_t covered = 0, black = 0;
    std::set<unsigned> colours;
    const std::size_t pixels = image.rgb.size() / 3;
    for (std::size_t p = 0; p < pixels; ++p) {
        const unsigned char* c = &image.rgb[3 * p];
        const int distance =
            std::abs(c[0] - background[0]) + std::abs(c[1] - background[1]) + std::abs(c[2] - background[2]);
        if (distance <= 30)
            continue;
        ++covered;
        black += c[0] == 0 && c[1] == 0 && c[2] == 0;
        colours.insert(unsigned(c[0]) << 16 | unsigned(c[1]) << 8 | c[2]);
    }
    const double fraction = pixels ? double(covered) / double(pixels) : 0.0;
    std::printf("body covers %.1f %% of the image, %zu distinct colours, %zu black pixels\n", 100.0 * fraction,
                colours.size(), black);
    ok = ok && fraction >= 0.10 && fraction <= 0.95 && colours.size() >= 64 && black == 0;
    return ok ? 0 : 1;
}
