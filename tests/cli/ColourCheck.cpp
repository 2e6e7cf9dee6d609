// ves_cli_colour_check FILE.png WIDTH HEIGHT #RRGGBB: an image of the installed programs shows
// organs, from the pixels alone: the PNG has the requested size, it is not blank (at least 64
// distinct colours), and at least 0.5 % of its pixels (and 200) are of the given organ colour as
// shading leaves it: a hue within 12 degrees of the colour's, at least half its saturation, and
// not near black (value >= 0.15). Prints the figures; exit status 1 when one fails.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "PngImage.hpp"

namespace {

struct Hsv {
    double hueDegrees = 0, saturation = 0, value = 0; // hue 0..360, the others 0..1
};

Hsv toHsv(int r, int g, int b)
{
    const int hi = std::max({r, g, b}), lo = std::min({r, g, b});
    Hsv out;
    out.value = hi / 255.0;
    out.saturation = hi > 0 ? double(hi - lo) / hi : 0.0;
    if (hi == lo)
        return out;
    const double span = hi - lo;
    if (hi == r)
        out.hueDegrees = 60.0 * std::fmod((g - b) / span + 6.0, 6.0);
    else if (hi == g)
        out.hueDegrees = 60.0 * ((b - r) / span + 2.0);
    else
        out.hueDegrees = 60.0 * ((r - g) / span + 4.0);
    return out;
}

} // namespace

int main(int argc, char** argv)
{
    unsigned colour = 0;
    if (argc != 5 || argv[4][0] != '#' || std::sscanf(argv[4] + 1, "%6x", &colour) != 1) {
        std::fprintf(stderr, "usage: ves_cli_colour_check FILE.png WIDTH HEIGHT #RRGGBB\n");
        return 2;
    }
    const ves::test::Image image = ves::test::readPng(argv[1]);
    const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
    bool ok = true;
    if (image.width != width || image.height != height) {
        std::printf("%s: size %dx%d, expected %dx%d\n", argv[1], image.width, image.height, width, height);
        ok = false;
    }
    const Hsv organ = toHsv(int(colour >> 16), int(colour >> 8 & 0xff), int(colour & 0xff));
    std::set<unsigned> colours;
    std::size_t matching = 0;
    const std::size_t pixels = image.rgb.size() / 3;
    for (std::size_t p = 0; p < pixels; ++p) {
        const unsigned char* c = &image.rgb[3 * p];
        colours.insert(unsigned(c[0]) << 16 | unsigned(c[1]) << 8 | c[2]);
        const Hsv hsv = toHsv(c[0], c[1], c[2]);
        const double hueDistance = std::min(std::fabs(hsv.hueDegrees - organ.hueDegrees),
                                            360.0 - std::fabs(hsv.hueDegrees - organ.hueDegrees));
        matching += hueDistance <= 12.0 && hsv.saturation >= 0.5 * organ.saturation && hsv.value >= 0.15;
    }
    const double fraction = pixels ? double(matching) / double(pixels) : 0.0;
    std::printf("%s: %zu distinct colours, %.2f %% of the pixels (%zu) of the colour %s\n", argv[1], colours.size(),
                100.0 * fraction, matching, argv[4]);
    ok = ok && colours.size() >= 64 && fraction >= 0.005 && matching >= 200;
    return ok ? 0 : 1;
}
