#include "tools/CutBench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <locale>

#include "render/VolumeRenderer.hpp"
#include "tools/BenchTiming.hpp"
#include "tools/OffscreenTarget.hpp"

namespace ves {

namespace {

std::string fixed(double v, int digits)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return buffer;
}

} // namespace

void cutBench(const std::vector<CutBenchData>& data, int frames, int rounds, int sizePx,
              const std::filesystem::path& outDir, std::ostream& md)
{
    std::ofstream csv(outDir / "cut.csv");
    if (!csv)
        throw std::runtime_error((outDir / "cut.csv").string() + ": cannot write");
    csv.imbue(std::locale::classic());
    csv << "data,configuration,ms_median,ratio_to_uncut\n";
    md << "## 10. Cuts (" << sizePx << " x " << sizePx << ", orbiting; the cut removes the side facing the camera)\n\n"
       << "| data | configuration | ms/frame | ratio to uncut |\n| --- | --- | --- | --- |\n";
    for (const CutBenchData& d : data) {
        VolumeRenderer renderer;
        renderer.setData(d.dataset->ct, d.dataset->labels ? &*d.dataset->labels : nullptr);
        OffscreenTarget target(sizePx, sizePx);
        Scene base = makeInitialScene(*d.dataset);
        const glm::dvec3 centre = renderer.centreMm();
        const double radius = renderer.radiusMm();
        base.camera = standardViewCamera(StandardView::Anterior, centre, radius, base.camera.fovYDegrees);
        struct Row {
            std::string name;
            std::function<void(Cuts&)> apply;
        };
        const std::vector<Row> rows = {
            {"uncut", [](Cuts&) {}},
            {"coronal cut through the centre", [&](Cuts& c) { c.planes = {CutPlane::alongWorldAxis(1, centre.y)}; }},
            {"axial cut through the centre", [&](Cuts& c) { c.planes = {CutPlane::alongWorldAxis(2, centre.z)}; }},
            {"coronal cut, label faces",
             [&](Cuts& c) {
                 c.planes = {CutPlane::alongWorldAxis(1, centre.y)};
                 c.face = CutFace::Labels;
             }},
            {"crop box, half the bounding radius about the centre",
             [&](Cuts& c) {
                 c.crop = {true, centre - 0.25 * radius, centre + 0.25 * radius};
             }},
            {"three planes and a crop box that remove nothing (clipping cost alone)",
             [&](Cuts& c) {
                 for (int a = 0; a < 3; ++a)
                     c.planes.push_back(CutPlane::alongWorldAxis(a, centre[a] + 2.0 * radius, CutSide::Positive));
                 c.crop = {true, centre - 2.0 * radius, centre + 2.0 * radius};
             }},
        };
        std::vector<Scene> scenes;
        for (const Row& r : rows) {
            scenes.push_back(base);
            r.apply(scenes.back().cuts);
        }
        std::vector<std::vector<double>> samples(rows.size());
        for (int round = 0; round < rounds; ++round)
            for (std::size_t i = 0; i < rows.size(); ++i)
                samples[i].push_back(frameTimeMs(renderer, scenes[i], target, frames));
        const double uncut = median(samples[0]);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const double ms = median(samples[i]);
            const double ratio = uncut > 0.0 ? ms / uncut : 0.0;
            csv << d.name << ",\"" << rows[i].name << "\"," << fixed(ms, 3) << "," << fixed(ratio, 3) << "\n";
            md << "| " << d.name << " | " << rows[i].name << " | " << fixed(ms, 1) << " | " << fixed(ratio, 2)
               << " |\n";
            std::cout << "  " << d.name << ": " << rows[i].name << ": " << fixed(ms, 1) << " ms (" << fixed(ratio, 2)
                      << "x uncut)\n";
        }
    }
    md << "\n";
}

} // namespace ves
