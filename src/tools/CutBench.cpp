#include "tools/CutBench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <locale>

#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

namespace ves {

namespace {

using Clock = std::chrono::steady_clock;

double medianOf(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Milliseconds per frame, median over `frames` frames orbiting 360 degrees about world z (two
// warm-up frames excluded, glFinish around each), as the other sections measure.
double frameTimeMs(VolumeRenderer& renderer, Scene scene, OffscreenTarget& target, int frames)
{
    const Camera start = scene.camera;
    std::vector<double> ms;
    for (int f = 0; f < frames + 2; ++f) {
        scene.camera = start;
        scene.camera.orbit({0, 0, 1}, 360.0 * f / std::max(frames, 1));
        glFinish();
        const auto t0 = Clock::now();
        renderer.render(scene, target.target());
        glFinish();
        if (f >= 2)
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return medianOf(ms);
}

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
        const double uncut = medianOf(samples[0]);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const double ms = medianOf(samples[i]);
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
