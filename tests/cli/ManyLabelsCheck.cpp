// ves_cli_many_labels RENDER OUTDIR: a label map of 65535 values as a user meets it. Writes a CT and a label
// map of 65535 distinct label values (1..65535, one per voxel of a 64 x 32 x 33 grid; the NIfTI
// files tests and tools write), runs `RENDER --ct CT --labels LABELS --out A.png`, and checks the
// command succeeds and the image shows the labels: many distinct colours (every label has a
// distinct default colour; one colour would mean the labels were lost). Prints the wall time of
// the command. Before, the command failed with "uploading the transfer functions: OpenGL error
// 0x0501".
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "PngImage.hpp"
#include "core/io/VolumeIO.hpp"
#include "core/model/Volume.hpp"

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: ves_cli_many_labels VESALIUS_RENDER OUTDIR\n");
        return 2;
    }
    const std::string render = argv[1], dir = argv[2];
    std::filesystem::create_directories(dir);
    ves::Volume ct;
    ct.grid.dims = {64, 32, 33};
    ct.values.assign(ct.grid.voxelCount(), 60.0f); // soft tissue: every label's TF is opaque there
    constexpr int kLabels = 65535;
    std::vector<std::int64_t> raw(ct.grid.voxelCount(), 0);
    for (int v = 0; v < kLabels; ++v)
        raw[static_cast<std::size_t>(v)] = v + 1;
    const ves::LabelMap labels = ves::makeLabelMap(ct.grid, ves::ScalarType::UInt16, raw, "65535 labels");
    const std::string ctPath = dir + "/ct.nii.gz", labelPath = dir + "/labels.nii.gz", out = dir + "/render.png";
    ves::writeVolume(ct, ctPath);
    ves::writeLabelMap(labels, labelPath);
    const std::string command =
        "'" + render + "' --ct '" + ctPath + "' --labels '" + labelPath + "' --size 96x96 --out '" + out + "'";
    std::printf("$ %s\n", command.c_str());
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    if (std::system(command.c_str()) != 0) {
        std::fprintf(stderr, "FAIL: the command failed\n");
        return 1;
    }
    std::printf("render_seconds: %.2f\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const ves::test::Image image = ves::test::readPng(out);
    const std::vector<unsigned char>& rgb = image.rgb;
    std::set<unsigned> colours;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
        colours.insert(unsigned(rgb[i]) << 16 | unsigned(rgb[i + 1]) << 8 | rgb[i + 2]);
    std::printf("distinct_colours: %zu\n", colours.size());
    // The label block covers much of the 96 x 96 view, one distinct colour per voxel column.
    if (colours.size() < 500) {
        std::fprintf(stderr, "FAIL: only %zu distinct colours; the labels do not show\n", colours.size());
        return 1;
    }
    return 0;
}
