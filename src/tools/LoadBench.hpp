#pragma once
// vesalius-bench's load section: how long opening a full-size CT takes and how much memory it
// needs, against nibabel reading the same files (the reference the goals are stated against), each
// program run as a process of its own so that wall time and peak resident memory are its own.
// Rounds are interleaved; medians are reported. Then the same data rendered at the window's default
// size: the full frame's time and the GPU memory per voxel (vesalius-render --frames).
#include <filesystem>
#include <iosfwd>

namespace ves {

struct LoadBenchOptions {
    std::filesystem::path dataDir; // ct.nii.gz and labels.nii.gz (bench/make-full-size-ct.py)
    std::filesystem::path binDir;  // where vesalius-probe and vesalius-render are
    std::filesystem::path outDir;  // load_full_size.csv goes here
    int rounds = 3;
};

// Writes section "8. Opening a full-size CT" to `md`; throws std::runtime_error when a program
// fails or the data is missing.
void loadBench(const LoadBenchOptions& options, std::ostream& md);

} // namespace ves
