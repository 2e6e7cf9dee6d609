#include "tools/SliceBench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include "core/model/Scene.hpp"
#include "core/slice/SliceImage.hpp"
#include "core/slice/SliceViewState.hpp"

namespace ves {

namespace {

using Clock = std::chrono::steady_clock;

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

std::string fixed(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    return buffer;
}

} // namespace

void sliceBench(const std::vector<SliceBenchData>& data, int rounds, bool quick, const std::string& csvPath,
                std::ostream& md)
{
    std::ofstream csv(csvPath);
    if (!csv)
        throw std::runtime_error(csvPath + ": cannot write");
    csv.imbue(std::locale::classic());
    csv << "data,orientation,labels,size_px,steps,ms_median,ms_p90,cpu_ms_median\n";
    constexpr int kSizePx = 512;
    const int steps = quick ? 8 : 40;
    md << "## 9. Slice views (`vesalius-bench --only slice`)\n\n"
       << "One slice view redraw: `renderSlice` at " << kSizePx << " x " << kSizePx
       << " (the slice fitted into the image, CT under the soft-tissue window, the label map drawn, the segment "
          "of every pixel kept for picking), stepping "
       << steps
       << " slices from the centre as the wheel does. Goal: at most 10 ms. Wall time, and the CPU time of "
          "the process during the redraw (all threads): on a shared machine the wall time includes waiting "
          "for a core, the CPU time does not.\n\n"
       << "| data | orientation | structures | ms median | ms p90 | CPU ms median |\n| --- | --- | --- | --- | --- | "
          "--- |\n";
    for (const SliceBenchData& d : data) {
        const Dataset& set = *d.dataset;
        const Scene scene = makeInitialScene(set);
        for (const SliceOrientation o : kSliceOrientations)
            for (const SliceLabelMode mode : {SliceLabelMode::Fill, SliceLabelMode::Outline}) {
                SliceStyle style;
                style.labels = mode;
                const SliceGeometry start = SliceGeometry::atCentre(set.ct.grid, o).fittedTo(kSizePx, kSizePx);
                std::vector<std::vector<double>> perRound(static_cast<std::size_t>(rounds));
                std::vector<double> cpuMs;
                for (int r = 0; r < rounds; ++r)
                    for (int s = 0; s < steps; ++s) {
                        const SliceGeometry g = start.steppedBy(s - steps / 2);
                        const auto t0 = Clock::now();
                        const std::clock_t c0 = std::clock();
                        const SliceImage image =
                            renderSlice(g, set.ct, set.labels ? &*set.labels : nullptr, scene, style);
                        const std::clock_t c1 = std::clock();
                        perRound[static_cast<std::size_t>(r)].push_back(
                            std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
                        cpuMs.push_back(1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC);
                        if (image.rgba.empty())
                            throw std::runtime_error("renderSlice returned an empty image");
                    }
                std::vector<double> medians, p90s;
                for (const std::vector<double>& v : perRound) {
                    medians.push_back(quantile(v, 0.5));
                    p90s.push_back(quantile(v, 0.9));
                }
                const double ms = quantile(medians, 0.5), p90 = quantile(p90s, 0.5), cpu = quantile(cpuMs, 0.5);
                csv << d.name << "," << toString(o) << "," << toString(mode) << "," << kSizePx << "," << steps << ","
                    << fixed(ms) << "," << fixed(p90) << "," << fixed(cpu) << "\n";
                md << "| " << d.name << " | " << toString(o) << " | " << toString(mode) << " | " << fixed(ms) << " | "
                   << fixed(p90) << " | " << fixed(cpu) << " |\n";
            }
    }
    md << "\n";
}

} // namespace ves
