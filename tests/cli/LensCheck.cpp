// ves_cli_lens_check RENDER OUTDIR X,Y,R: runs `RENDER --phantom --out A.png` and the same with
// `--lens X,Y,R`, reads both PNGs and computes the PSNR of the RGB channels over the pixels inside
// the lens disc and over those outside it, with its own arithmetic (not the code under test).
// Prints both and fails unless inside < 25 dB (the lens shows something else) and outside >= 35 dB
// (the context is kept).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "PngImage.hpp"

using ves::test::Image;
using ves::test::readPng;

namespace {

void run(const std::string& command)
{
    std::printf("$ %s\n", command.c_str());
    std::fflush(stdout);
    if (std::system(command.c_str()) != 0) {
        std::fprintf(stderr, "the command failed\n");
        std::exit(2);
    }
}

double psnr(double squaredError, double samples)
{
    if (samples <= 0)
        return std::numeric_limits<double>::quiet_NaN();
    const double mse = squaredError / samples;
    return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: ves_cli_lens_check VESALIUS_RENDER OUTDIR X,Y,R\n");
        return 2;
    }
    const std::string render = argv[1], dir = argv[2], lens = argv[3];
    double cx = 0, cy = 0, r = 0;
    char c1 = 0, c2 = 0;
    std::istringstream in(lens);
    in.imbue(std::locale::classic());
    if (!(in >> cx >> c1 >> cy >> c2 >> r) || c1 != ',' || c2 != ',') {
        std::fprintf(stderr, "bad lens '%s'\n", lens.c_str());
        return 2;
    }
    std::filesystem::create_directories(dir);
    const std::string plainPath = dir + "/without-lens.png", lensPath = dir + "/with-lens.png";
    run("'" + render + "' --phantom --out '" + plainPath + "'");
    run("'" + render + "' --phantom --lens " + lens + " --out '" + lensPath + "'");
    const Image a = readPng(plainPath), b = readPng(lensPath);
    if (a.width != b.width || a.height != b.height || a.width <= 0) {
        std::fprintf(stderr, "the images differ in size\n");
        return 1;
    }
    // The lens as vesalius-render documents it: centre in 0..1 viewport coordinates with (0, 0) at
    // the bottom left, radius relative to min(width, height). PNG rows are top first.
    const double px = cx * a.width, py = (1.0 - cy) * a.height, pr = r * std::min(a.width, a.height);
    double errIn = 0, errOut = 0, nIn = 0, nOut = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const double d = std::hypot(x + 0.5 - px, y + 0.5 - py);
            double e = 0;
            for (int ch = 0; ch < 3; ++ch) {
                const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 3 + ch;
                const double diff = double(a.rgb[i]) - double(b.rgb[i]);
                e += diff * diff;
            }
            (d < pr ? errIn : errOut) += e;
            (d < pr ? nIn : nOut) += 3;
        }
    const double inside = psnr(errIn, nIn), outside = psnr(errOut, nOut);
    std::printf("psnr_inside_db: %.2f\npsnr_outside_db: %.2f\n", inside, outside);
    bool ok = true;
    if (!(inside < 25.0)) {
        std::fprintf(stderr, "FAIL: inside the lens the image barely changes (PSNR %.2f dB, want < 25)\n", inside);
        ok = false;
    }
    if (!(outside >= 35.0)) {
        std::fprintf(stderr, "FAIL: outside the lens the image changes (PSNR %.2f dB, want >= 35)\n", outside);
        ok = false;
    }
    return ok ? 0 : 1;
}
