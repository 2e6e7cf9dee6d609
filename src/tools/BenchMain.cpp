// vesalius-bench (T2): measures what the renderer costs, headless through EGL, and writes CSV and
// Markdown under an output folder (docs/benchmarks by default; scripts/bench/plots.py draws the
// plots). Sections: the thesis's tables, what accuracy costs in time, how cost grows, and
// scene-aware work. Every frame time is the median over an orbit of the camera, two warm-up
// frames excluded, glFinish around each frame; every ratio is measured in the same run.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/InteractionBench.hpp"
#include "core/SettingRanges.hpp"
#include "core/io/Dataset.hpp"
#include "core/io/DatasetProbe.hpp"
#include "core/io/VolumeIO.hpp"
#include "core/labels/LabelLayout.hpp"
#include "core/phantom/Phantom.hpp"
#include "core/raycast/ImageMetrics.hpp"
#include "core/util/HugePageMalloc.hpp"
#include "render/LabelOverlay.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/BenchTiming.hpp"
#include "tools/CutBench.hpp"
#include "tools/EglContext.hpp"
#include "tools/LoadBench.hpp"
#include "tools/OffscreenTarget.hpp"
#include "tools/SliceBench.hpp"

namespace fs = std::filesystem;
using namespace ves;
using Clock = std::chrono::steady_clock;

namespace {

const char* kUsage = R"(usage: vesalius-bench [options]
  --out-dir DIR   where CSV and Markdown go (default docs/benchmarks)
  --data DIR      the real CT folder with ct.nii.gz, labels.nii.gz and classes.tsv (default: the
                  environment variable VESALIUS_BENCH_DATA; without either, the phantom only)
  --frames N      frames per measurement (default 12)
  --rounds N      interleaved rounds per measurement; the median is reported (default 3)
  --quick         a reduced set in well under two minutes (CI smoke; no assertions)
  --full-size DIR a full-size CT folder (ct.nii.gz, labels.nii.gz; bench/make-full-size-ct.py makes
                  one) for the load section (default: the environment variable
                  VESALIUS_BENCH_FULL_SIZE; without either, the load section is skipped)
  --only SECTION  run one section: thesis, accuracy, scaling, scene, load, boundaries, slice, cut
  --interaction [--ct CT --labels L --classes C] [--seconds S]
                  the real window (needs a display: xvfb-run) at 1280x800, dragged for S seconds
                  (default 10) with probe events; prints the drag frames' median resolution
                  scale and the time from the release to the full-quality frame, then, as
                  the last lines, event_latency_p99_ms and drag_ms_per_frame_median
  --cpu-time      time frames by the process's CPU time (all threads) instead of the wall clock:
                  the work per frame, steadier on a busy shared machine (ms columns then mean
                  CPU ms; ratios stay comparable)
  --help          this text
)";

struct Options {
    fs::path outDir = "docs/benchmarks";
    fs::path dataDir;     // empty: the phantom only
    fs::path fullSizeDir; // empty: no load section
    int frames = 12;
    int rounds = 3;
    bool quick = false;
    std::string only; // empty: every section
    bool runs(const std::string& section) const { return only.empty() || only == section; }
};

struct Data {
    std::string name; // "phantom" or "ct"
    Dataset dataset;
};

std::vector<std::uint8_t> renderOnce(VolumeRenderer& renderer, const Scene& scene, OffscreenTarget& target,
                                     const RenderOptions& options = {})
{
    renderer.render(scene, target.target(), options);
    return target.readPixels();
}

class Csv {
public:
    Csv(const fs::path& path, const std::string& header) : m_out(path)
    {
        if (!m_out)
            throw std::runtime_error(path.string() + ": cannot write");
        m_out.imbue(std::locale::classic());
        m_out << header << "\n";
    }
    template <typename... T> void row(const T&... values)
    {
        std::size_t n = 0;
        ((m_out << (n++ ? "," : "") << values), ...);
        m_out << "\n";
        m_out.flush();
    }

private:
    std::ofstream m_out;
};

std::string fixed(double v, int digits = 3)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return buffer;
}

Scene baseScene(const Data& d)
{
    Scene s = makeInitialScene(d.dataset);
    glm::dvec3 centre;
    double radius = 1.0;
    boundingSphere(d.dataset.ct.grid, centre, radius);
    s.camera = standardViewCamera(StandardView::Anterior, centre, radius, s.camera.fovYDegrees);
    return s;
}

// 1. The thesis's tables 5.1 and 5.2 at 256 x 256.
void thesisTables(const Options& o, std::vector<Data>& data, Csv& csv, std::ostream& md)
{
    md << "## 1. The thesis's tables (256 x 256)\n\n"
       << "| data | configuration | ms/frame | ratio | thesis ratio (thorax / hand) |\n| --- | --- | --- | --- | --- "
          "|\n";
    for (Data& d : data) {
        VolumeRenderer renderer;
        renderer.setData(d.dataset.ct, d.dataset.labels ? &*d.dataset.labels : nullptr);
        OffscreenTarget target(256, 256);
        const Scene base = baseScene(d);
        struct Row {
            std::string name;
            std::function<void(Scene&)> apply;
            double thoraxRatio, handRatio;
            bool shadingTable;
        };
        const std::vector<Row> rows = {
            {"front-to-back", [](Scene&) {}, 1.0, 1.0, false},
            {"front-to-back, no ERT", [](Scene& s) { s.settings.ertThreshold = 1.0; }, 37.0 / 29.4, 27.8 / 18.2, false},
            {"importance-aware, no measures (compiles to front-to-back)",
             [](Scene& s) {
                 s.settings.composition = CompositionMode::ImportanceAware;
                 s.settings.weights = {1, 0, 0, 0, 0, 0};
             },
             38.5 / 29.4, 28.6 / 18.2, false},
            {"importance-aware, segment measure",
             [](Scene& s) {
                 s.settings.composition = CompositionMode::ImportanceAware;
                 s.settings.weights = {1, 0, 0, 0, 1, 0};
             },
             0.0, 0.0, false},
            {"importance-aware, all measures",
             [](Scene& s) {
                 s.settings.composition = CompositionMode::ImportanceAware;
                 s.settings.weights = {1, 0.5, 0.5, 0.5, 1, 0.5};
             },
             43.5 / 29.4, 38.5 / 18.2, false},
            {"Blinn-Phong", [](Scene& s) { s.settings.shading = ShadingMode::BlinnPhong; }, 1.0, 1.0, true},
            {"tone", [](Scene& s) { s.settings.shading = ShadingMode::Tone; }, 83.3 / 76.9, 71.4 / 66.7, true},
        };
        std::vector<Scene> scenes;
        for (const Row& r : rows) {
            scenes.push_back(base);
            r.apply(scenes.back());
        }
        const std::vector<double> times = interleaved(
            o.rounds, rows.size(), [&](std::size_t i) { return frameTimeMs(renderer, scenes[i], target, o.frames); });
        const double reference = times[0], blinnPhong = times[5];
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const Row& r = rows[i];
            const double ms = times[i];
            const double ratio = ms / (r.shadingTable ? blinnPhong : reference);
            const std::string thesis =
                r.thoraxRatio > 0 ? fixed(r.thoraxRatio, 2) + " / " + fixed(r.handRatio, 2) : std::string("-");
            csv.row(d.name, "\"" + r.name + "\"", fixed(ms), fixed(ratio), fixed(r.thoraxRatio, 3),
                    fixed(r.handRatio, 3));
            md << "| " << d.name << " | " << r.name << " | " << fixed(ms, 1) << " | " << fixed(ratio, 2) << " | "
               << thesis << " |\n";
            std::cout << "  " << d.name << ": " << r.name << ": " << fixed(ms, 1) << " ms (" << fixed(ratio, 2)
                      << "x)\n";
        }
    }
    md << "\nRatios: to front-to-back (composition rows) and to Blinn-Phong (shading rows), measured in the same "
          "run.\n\n";
}

// 2. What accuracy costs: error against a high-quality reference against frame time.
void accuracy(const Options& o, std::vector<Data>& data, Csv& csv, std::ostream& md)
{
    md << "## 2. What accuracy costs (256 x 256)\n\n"
       << "Reference: the GPU at 16 samples per voxel, ERT off (jittered: at 16 samples per voxel its noise is "
          "negligible and it has no wood-grain rings). Error: CIE76 delta-E in CIELAB "
          "(2.3 = just noticeable), the same after a 1-pixel blur of both images (spatial dE, as the eye sees it at "
          "a normal distance: noise averages out, rings stay), the 99th percentile and PSNR, over the anterior "
          "view; time: median over the orbit.\n\n"
       << "| data | knob | value | ms/frame | mean dE | spatial dE | p99 dE | PSNR dB | default |\n"
       << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (Data& d : data) {
        VolumeRenderer renderer;
        renderer.setData(d.dataset.ct, d.dataset.labels ? &*d.dataset.labels : nullptr);
        OffscreenTarget target(256, 256);
        const Scene base = baseScene(d);
        Scene reference = base;
        reference.settings.samplesPerVoxel = 16.0;
        reference.settings.ertThreshold = 1.0;
        reference.settings.jitter = true; // at 16 samples per voxel its noise is negligible, and it has no rings
        const std::vector<std::uint8_t> referenceImage = renderOnce(renderer, reference, target);
        struct Knob {
            std::string knob, value;
            std::function<void(Scene&, RenderOptions&)> apply;
            bool isDefault;
        };
        std::vector<Knob> knobs;
        for (double spv : o.quick ? std::vector<double>{0.5, 1, 2} : std::vector<double>{0.25, 0.5, 1, 2, 4, 8})
            knobs.push_back({"samples_per_voxel", fixed(spv, 2),
                             [spv](Scene& s, RenderOptions&) { s.settings.samplesPerVoxel = spv; }, spv == 1.0});
        for (double ert : o.quick ? std::vector<double>{0.9, 1.0} : std::vector<double>{0.9, 0.95, 0.98, 0.99, 1.0})
            knobs.push_back({"ert", fixed(ert, 3), [ert](Scene& s, RenderOptions&) { s.settings.ertThreshold = ert; },
                             ert == 0.99});
        knobs.push_back({"jitter", "off", [](Scene& s, RenderOptions&) { s.settings.jitter = false; }, false});
        knobs.push_back({"jitter", "on", [](Scene& s, RenderOptions&) { s.settings.jitter = true; }, true});
        knobs.push_back(
            {"boundaries", "voxel", [](Scene& s, RenderOptions&) { s.settings.smoothBoundaries = false; }, false});
        for (double r : o.quick ? std::vector<double>{0.5} : std::vector<double>{0.5, 0.25})
            knobs.push_back({"interaction_resolution", fixed(r, 2),
                             [r](Scene&, RenderOptions& ro) { ro.resolutionScale = r; }, false});
        knobs.push_back({"interaction_quality", "0.5 res, 0.5 samples",
                         [](Scene& s, RenderOptions& ro) {
                             ro.resolutionScale = s.settings.interactionResolution;
                             ro.sampleScale = s.settings.interactionSamples;
                         },
                         false});
        std::vector<Scene> scenes;
        std::vector<RenderOptions> options;
        for (const Knob& k : knobs) {
            scenes.push_back(base);
            options.emplace_back();
            k.apply(scenes.back(), options.back());
        }
        const std::vector<double> times = interleaved(o.rounds, knobs.size(), [&](std::size_t i) {
            return frameTimeMs(renderer, scenes[i], target, o.frames, options[i]);
        });
        for (std::size_t i = 0; i < knobs.size(); ++i) {
            const Knob& k = knobs[i];
            const ImageError e =
                compareImages(renderOnce(renderer, scenes[i], target, options[i]), referenceImage, 256, 256);
            const double ms = times[i];
            csv.row(d.name, k.knob, "\"" + k.value + "\"", fixed(ms), fixed(e.deltaEMean), fixed(e.deltaEP99),
                    fixed(std::min(e.psnrDb, 99.0)), k.isDefault ? 1 : 0, fixed(e.spatialDeltaEMean));
            md << "| " << d.name << " | " << k.knob << " | " << k.value << " | " << fixed(ms, 1) << " | "
               << fixed(e.deltaEMean, 2) << " | " << fixed(e.spatialDeltaEMean, 2) << " | " << fixed(e.deltaEP99, 2)
               << " | " << fixed(e.psnrDb, 1) << " | " << (k.isDefault ? "yes" : "") << " |\n";
            std::cout << "  " << d.name << ": " << k.knob << "=" << k.value << ": " << fixed(ms, 1) << " ms, dE "
                      << fixed(e.deltaEMean, 2) << ", spatial dE " << fixed(e.spatialDeltaEMean, 2) << "\n";
        }
    }
    md << "\n";
}

double peakRssMb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
}

// 3. How cost grows with the viewport, the voxel count and the number of labels; load time.
void scaling(const Options& o, std::vector<Data>& data, const fs::path& out, std::ostream& md)
{
    md << "## 3. How cost grows\n\n";
    {
        Csv csv(out / "scaling_viewport.csv", "data,pixels,ms_median");
        md << "| data | viewport | ms/frame |\n| --- | --- | --- |\n";
        for (Data& d : data) {
            VolumeRenderer renderer;
            renderer.setData(d.dataset.ct, d.dataset.labels ? &*d.dataset.labels : nullptr);
            const std::vector<int> sides = o.quick ? std::vector<int>{128, 256} : std::vector<int>{256, 512, 768, 1024};
            std::vector<std::unique_ptr<OffscreenTarget>> targets;
            for (int side : sides)
                targets.push_back(std::make_unique<OffscreenTarget>(side, side));
            const Scene scene = baseScene(d);
            const std::vector<double> times = interleaved(o.rounds, sides.size(), [&](std::size_t i) {
                return frameTimeMs(renderer, scene, *targets[i], o.quick ? 4 : std::max(4, o.frames / 2));
            });
            for (std::size_t i = 0; i < sides.size(); ++i) {
                csv.row(d.name, sides[i] * sides[i], fixed(times[i]));
                md << "| " << d.name << " | " << sides[i] << " x " << sides[i] << " | " << fixed(times[i], 1) << " |\n";
                std::cout << "  " << d.name << " " << sides[i] << "^2: " << fixed(times[i], 1) << " ms\n";
            }
        }
        md << "\n";
    }
    Csv voxelsCsv(out / "scaling_voxels.csv", "voxel_mm,voxels,ms_median");
    Csv loadCsv(out / "load.csv", "voxel_mm,voxels,load_ms,peak_rss_mb");
    md << "| phantom voxel | voxels | ms/frame (256 x 256) | load ms (NIfTI) | peak RSS MB |\n| --- | --- | --- | --- "
          "| --- "
          "|\n";
    const fs::path tmp = fs::temp_directory_path() / "vesalius-bench";
    fs::create_directories(tmp);
    for (double mm : o.quick ? std::vector<double>{4.0} : std::vector<double>{4.0, 2.0, 1.0}) {
        {
            PhantomData p = generatePhantom(mm);
            writeVolume(p.ct, tmp / "ct.nii.gz");
            writeLabelMap(p.labels, tmp / "labels.nii.gz");
        }
        DatasetSpec spec;
        spec.ct = tmp / "ct.nii.gz";
        spec.labels = tmp / "labels.nii.gz";
        Diagnostics diagnostics;
        const auto t0 = Clock::now();
        Data d{"phantom", loadDataset(spec, diagnostics)};
        const double loadMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        const double rss = peakRssMb();
        VolumeRenderer renderer;
        renderer.setData(d.dataset.ct, &*d.dataset.labels);
        OffscreenTarget target(256, 256);
        const double ms = frameTimeMs(renderer, baseScene(d), target, o.quick ? 4 : o.frames / 2);
        const auto voxels = static_cast<long long>(d.dataset.ct.grid.voxelCount());
        voxelsCsv.row(fixed(mm, 1), voxels, fixed(ms));
        loadCsv.row(fixed(mm, 1), voxels, fixed(loadMs, 1), fixed(rss, 1));
        md << "| " << fixed(mm, 1) << " mm | " << voxels << " | " << fixed(ms, 1) << " | " << fixed(loadMs, 0) << " | "
           << fixed(rss, 0) << " |\n";
        std::cout << "  phantom " << mm << " mm: " << voxels << " voxels, " << fixed(ms, 1) << " ms/frame, load "
                  << fixed(loadMs, 0) << " ms\n";
    }
    fs::remove_all(tmp);
    md << "\nPeak RSS is the process's high-water mark after each load (sizes grow, so each row bounds its load).\n\n";

    // Label layout time against the number of labels, on the phantom's ID map at 1280 x 800.
    Csv labelsCsv(out / "labels_layout.csv", "labels,ms_median");
    md << "| label requests | placed | ms per layout (1280 x 800) |\n| --- | --- | --- |\n";
    Data& d = data.front();
    VolumeRenderer renderer;
    renderer.setData(d.dataset.ct, &*d.dataset.labels);
    OffscreenTarget target(1280, 800);
    Scene scene = baseScene(d);
    renderer.render(scene, target.target(), {true});
    const IdImage image = toIdImage(renderer.readIdMap());
    std::vector<LabelRequest> all = labelRequests(scene, d.dataset.anatomy, "");
    for (LabelRequest& r : all)
        r.textSizePx = {7.0f * static_cast<float>(r.caption.size()), 16.0f};
    for (std::size_t n : {5u, 10u, 20u, 40u, 60u}) {
        if (n > all.size() && n != 60u)
            continue;
        const std::vector<LabelRequest> requests(all.begin(), all.begin() + static_cast<long>(std::min(n, all.size())));
        std::vector<double> ms;
        std::size_t placed = 0;
        for (int i = 0; i < (o.quick ? 3 : 15); ++i) {
            const auto t0 = Clock::now();
            placed = layoutLabels(image, requests).labels.size();
            ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
        labelsCsv.row(requests.size(), fixed(median(ms)));
        md << "| " << requests.size() << " | " << placed << " | " << fixed(median(ms), 2) << " |\n";
    }
    md << "\n";
}

// 4. Scene-aware work: hiding context makes frames faster; compiling only what the scene needs.
void sceneAware(const Options& o, std::vector<Data>& data, Csv& csv, std::ostream& md)
{
    md << "## 4. Scene-aware work (256 x 256)\n\n| data | configuration | ms/frame |\n| --- | --- | --- |\n";
    for (Data& d : data) {
        VolumeRenderer renderer;
        renderer.setData(d.dataset.ct, d.dataset.labels ? &*d.dataset.labels : nullptr);
        OffscreenTarget target(256, 256);
        const Scene base = baseScene(d);
        const auto hideContext = [&d](Scene& s) {
            for (const char* group : {"Integumentary system", "Skeletal system", "Muscular system"})
                try {
                    for (std::size_t seg : segmentsMatching(d.dataset.anatomy, s, group))
                        s.segments[seg].visibility = SegmentVisibility::Hidden;
                } catch (const std::exception&) {
                    // The group may not exist in this description.
                }
            s.segments[0].visibility = SegmentVisibility::Hidden;
        };
        // "Every effect on": every measure, the lens, darkening and the ID output compiled in
        // but set so they change (almost) nothing: the cost of an uber-shader.
        const auto everyEffect = [](Scene& s) {
            s.settings.composition = CompositionMode::ImportanceAware;
            s.settings.weights = {1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6};
            s.settings.silhouetteDarkening = 1e-6;
            s.lens.enabled = true;
            s.lens.radius = 5.0;
        };
        struct Row {
            std::string name;
            std::function<void(Scene&)> apply;
            bool idMap;
        };
        const std::vector<Row> rows = {
            {"everything visible", [](Scene&) {}, false},
            {"context, skin, fat, muscles, skeleton hidden", hideContext, false},
            {"same, empty-space skipping off",
             [&](Scene& s) {
                 hideContext(s);
                 s.settings.emptySpaceSkipping = false;
             },
             false},
            {"only what the scene needs (default variant)", [](Scene&) {}, false},
            {"every effect compiled in, set to no effect", everyEffect, true},
        };
        std::vector<Scene> scenes;
        for (const Row& r : rows) {
            scenes.push_back(base);
            r.apply(scenes.back());
        }
        const std::vector<double> times = interleaved(o.rounds, rows.size(), [&](std::size_t i) {
            RenderOptions ro;
            ro.idMap = rows[i].idMap && d.dataset.labels;
            return frameTimeMs(renderer, scenes[i], target, o.frames, ro);
        });
        for (std::size_t i = 0; i < rows.size(); ++i) {
            csv.row(d.name, "\"" + rows[i].name + "\"", fixed(times[i]));
            md << "| " << d.name << " | " << rows[i].name << " | " << fixed(times[i], 1) << " |\n";
            std::cout << "  " << d.name << ": " << rows[i].name << ": " << fixed(times[i], 1) << " ms\n";
        }
    }
    md << "\n";
}

// 5. Smooth boundaries (R9, the default) against voxel boundaries: the cost side by side, and the
// quality on a coarse grid: the phantom at 3 mm against the phantom at 1 mm, same camera.
void boundaries(const Options& o, std::vector<Data>& data, const fs::path& out, std::ostream& md)
{
    Csv costCsv(out / "boundaries_cost.csv", "data,voxel_ms_median,smooth_ms_median,ratio");
    Csv qualityCsv(out / "boundaries_quality.csv",
                   "data,coarse_mm,fine_mm,boundaries,spatial_delta_e_mean,delta_e_mean,psnr_db");
    md << "## 6. Smooth boundaries (256 x 256)\n\n"
       << "| data | voxel boundaries ms/frame | smooth ms/frame (default) | ratio |\n| --- | --- | --- | --- |\n";
    for (Data& d : data) {
        if (!d.dataset.labels)
            continue;
        VolumeRenderer renderer;
        renderer.setData(d.dataset.ct, &*d.dataset.labels);
        OffscreenTarget target(256, 256);
        Scene voxel = baseScene(d), smooth = baseScene(d);
        voxel.settings.smoothBoundaries = false;
        smooth.settings.smoothBoundaries = true;
        const std::vector<double> times = interleaved(o.rounds, 2, [&](std::size_t i) {
            return frameTimeMs(renderer, i == 0 ? voxel : smooth, target, o.frames);
        });
        const double ratio = times[1] / times[0];
        costCsv.row(d.name, fixed(times[0]), fixed(times[1]), fixed(ratio));
        md << "| " << d.name << " | " << fixed(times[0], 1) << " | " << fixed(times[1], 1) << " | " << fixed(ratio, 2)
           << " |\n";
        std::cout << "  " << d.name << ": voxel " << fixed(times[0], 1) << " ms, smooth " << fixed(times[1], 1)
                  << " ms (" << fixed(ratio, 2) << "x)\n";
    }
    // Quality: what a coarse scan looks like against a fine one of the same body.
    const double coarseMm = 3.0, fineMm = o.quick ? 2.0 : 1.0;
    const auto phantomData = [](double mm) {
        PhantomData p = generatePhantom(mm);
        return Data{"phantom", Dataset{"phantom", std::move(p.ct), std::move(p.labels), std::move(p.anatomy), {}}};
    };
    const Data fine = phantomData(fineMm), coarse = phantomData(coarseMm);
    const Scene fineScene = baseScene(fine);
    const auto render = [&](const Data& d, bool smoothBoundaries) {
        VolumeRenderer renderer;
        renderer.setData(d.dataset.ct, &*d.dataset.labels);
        OffscreenTarget target(256, 256);
        Scene scene = baseScene(d);
        scene.camera = fineScene.camera; // the same view of the same body
        scene.settings.smoothBoundaries = smoothBoundaries;
        return renderOnce(renderer, scene, target);
    };
    const std::vector<std::uint8_t> reference = render(fine, true);
    md << "\nThe phantom at " << fixed(coarseMm, 0) << " mm against the phantom at " << fixed(fineMm, 0)
       << " mm with smooth boundaries (defaults otherwise, anterior view, same camera): spatial dE is the mean CIE76 "
          "delta-E after a 1-pixel blur of both images.\n\n"
       << "| boundaries at " << fixed(coarseMm, 0)
       << " mm | spatial dE | mean dE | PSNR dB |\n| --- | --- | --- | --- |\n";
    for (bool smoothBoundaries : {false, true}) {
        const ImageError e = compareImages(render(coarse, smoothBoundaries), reference, 256, 256);
        const char* name = smoothBoundaries ? "smooth (default)" : "voxel";
        qualityCsv.row("phantom", fixed(coarseMm, 1), fixed(fineMm, 1), smoothBoundaries ? "smooth" : "voxel",
                       fixed(e.spatialDeltaEMean), fixed(e.deltaEMean), fixed(std::min(e.psnrDb, 99.0)));
        md << "| " << name << " | " << fixed(e.spatialDeltaEMean, 2) << " | " << fixed(e.deltaEMean, 2) << " | "
           << fixed(e.psnrDb, 1) << " |\n";
        std::cout << "  phantom " << fixed(coarseMm, 0) << " mm vs " << fixed(fineMm, 0) << " mm, " << name
                  << ": spatial dE " << fixed(e.spatialDeltaEMean, 2) << "\n";
    }
    md << "\n";
}

// A whole number within its declared range (core/SettingRanges.hpp), or exit 2 with the range.
double numberInRange(const std::string& option, const std::string& text, const NumericRange& range)
{
    const std::optional<double> v = parseNumber(text);
    if (!v || !range.contains(*v) || *v != std::floor(*v)) {
        std::cerr << "vesalius-bench: " << option << " must be a whole number in " << range.text() << ", got '" << text
                  << "'\n";
        std::exit(2);
    }
    return *v;
}

Options parse(int argc, char** argv)
{
    Options o;
    if (const char* data = std::getenv("VESALIUS_BENCH_DATA"))
        o.dataDir = data;
    if (const char* fullSize = std::getenv("VESALIUS_BENCH_FULL_SIZE"))
        o.fullSizeDir = fullSize;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "vesalius-bench: " << a << " needs a value\n\n" << kUsage;
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::cout << kUsage;
            std::exit(0);
        } else if (a == "--out-dir") {
            o.outDir = value();
        } else if (a == "--data") {
            o.dataDir = value();
        } else if (a == "--full-size") {
            o.fullSizeDir = value();
        } else if (a == "--frames") {
            o.frames = static_cast<int>(numberInRange(a, value(), ranges::kBenchFrames));
        } else if (a == "--rounds") {
            o.rounds = static_cast<int>(numberInRange(a, value(), ranges::kBenchRounds));
        } else if (a == "--quick") {
            o.quick = true;
        } else if (a == "--cpu-time") {
            setBenchCpuTime(true);
        } else if (a == "--only") {
            o.only = value();
            if (o.only != "thesis" && o.only != "accuracy" && o.only != "scaling" && o.only != "scene" &&
                o.only != "load" && o.only != "boundaries" && o.only != "slice" && o.only != "cut") {
                std::cerr << "vesalius-bench: --only must be thesis, accuracy, scaling, scene, load, boundaries, slice "
                             "or cut\n";
                std::exit(2);
            }
        } else {
            std::cerr << "vesalius-bench: unknown argument '" << a << "'\n\n" << kUsage;
            std::exit(2);
        }
    }
    if (o.quick) {
        o.frames = std::min(o.frames, 4);
        o.rounds = 1;
    }
    return o;
}

} // namespace

int main(int argc, char** argv)
{
    ves::reexecWithHugePageMalloc(argv);
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--interaction")
            return runInteractionBench(argc, argv);
    std::setlocale(LC_NUMERIC, "C");
    const Options o = parse(argc, argv);
    try {
        fs::create_directories(o.outDir);
        const EglContext context;
        std::vector<Data> data;
        {
            PhantomData p = generatePhantom(o.quick ? 4.0 : 2.0);
            data.push_back(
                {"phantom", Dataset{"phantom", std::move(p.ct), std::move(p.labels), std::move(p.anatomy), {}}});
        }
        if (!o.dataDir.empty() && fs::exists(o.dataDir / "ct.nii.gz")) {
            DatasetSpec spec;
            spec.ct = o.dataDir / "ct.nii.gz";
            spec.labels = o.dataDir / "labels.nii.gz";
            spec.classes = o.dataDir / "classes.tsv";
            // Through the crash-isolating probe first, as every front end loads (core/io/DatasetProbe).
            const ProbeResult probe = probeDataset(probeBesideExecutable(), spec);
            if (probe.status == ProbeResult::Status::Refused || probe.status == ProbeResult::Status::Crashed)
                throw std::runtime_error(probe.message);
            Diagnostics diagnostics;
            data.push_back({"ct", loadDataset(spec, diagnostics)});
        } else {
            if (o.dataDir.empty())
                std::cout << "no real CT given (--data DIR or VESALIUS_BENCH_DATA): phantom only\n";
            else
                std::cout << "real CT not found at " << o.dataDir << ": phantom only\n";
        }
        std::ofstream md(o.outDir / (o.quick          ? "results-quick.md"
                                     : o.only.empty() ? "results.md"
                                                      : "results-" + o.only + ".md"));
        md.imbue(std::locale::classic());
        md << "# vesalius-bench results\n\nMachine: " << std::thread::hardware_concurrency()
           << " CPU threads; renderer: " << context.rendererName() << "; " << o.frames
           << " frames per measurement (median, 2 warm-up frames excluded), " << o.rounds
           << " interleaved rounds (median)" << (o.quick ? "; quick set" : "") << ".\n\n";
        std::cout << "renderer: " << context.rendererName() << "\n";
        if (o.runs("thesis")) {
            std::cout << "1. thesis tables\n";
            Csv csv(o.outDir / "thesis_tables.csv",
                    "data,configuration,ms_median,ratio_to_ftb,thesis_ratio,thesis_ratio_hand");
            thesisTables(o, data, csv, md);
        }
        if (o.runs("accuracy")) {
            std::cout << "2. accuracy\n";
            Csv csv(o.outDir / "accuracy.csv",
                    "data,knob,value,ms_median,delta_e_mean,delta_e_p99,psnr_db,is_default,spatial_delta_e_mean");
            accuracy(o, data, csv, md);
        }
        if (o.runs("scaling")) {
            std::cout << "3. scaling\n";
            scaling(o, data, o.outDir, md);
        }
        if (o.runs("scene")) {
            std::cout << "4. scene-aware work\n";
            Csv csv(o.outDir / "scene_aware.csv", "data,configuration,ms_median");
            sceneAware(o, data, csv, md);
        }
        if (o.runs("load")) {
            if (o.fullSizeDir.empty()) {
                std::cout << "8. load: skipped (no --full-size DIR or VESALIUS_BENCH_FULL_SIZE)\n";
            } else {
                std::cout << "8. opening a full-size CT\n";
                std::error_code ec;
                loadBench({o.fullSizeDir, fs::read_symlink("/proc/self/exe", ec).parent_path(), o.outDir, o.rounds},
                          md);
            }
        }
        if (o.runs("boundaries")) {
            std::cout << "6. smooth boundaries\n";
            boundaries(o, data, o.outDir, md);
        }
        if (o.runs("slice")) {
            std::cout << "9. slice views\n";
            std::vector<SliceBenchData> slices;
            for (const Data& d : data)
                slices.push_back({d.name, &d.dataset});
            sliceBench(slices, o.rounds, o.quick, (o.outDir / "slice_views.csv").string(), md);
        }
        if (o.runs("cut")) {
            std::cout << "10. cuts\n";
            std::vector<CutBenchData> cutData;
            for (const Data& d : data)
                cutData.push_back({d.name, &d.dataset});
            cutBench(cutData, o.frames, o.rounds, o.quick ? 256 : 512, o.outDir, md);
        }
        std::cout << "wrote " << o.outDir.string() << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vesalius-bench: " << e.what() << "\n";
        return 1;
    }
}
