// Time per layout: 60 labels on a 1280 x 800 ID image of organ-like blobs.
#include <benchmark/benchmark.h>

#include "core/labels/LabelLayout.hpp"
#include "core/labels/SegmentAnchors.hpp"
#include "labels/LabelTestScenes.hpp"

using namespace ves;

namespace {
void benchLayout(benchmark::State& state)
{
    const IdImage image = test::render(test::organScene(1280, 800, 60, 42));
    const auto requests = test::requestsFor(60, 42, 7);
    LabelLayoutSettings settings;
    settings.reductionFactor = static_cast<int>(state.range(0));
    std::size_t placed = 0;
    for (auto _ : state) {
        const LabelLayout layout = layoutLabels(image, requests, settings);
        placed = layout.labels.size();
        benchmark::DoNotOptimize(layout.labels.data());
    }
    state.counters["placed"] = static_cast<double>(placed);
}
BENCHMARK(benchLayout)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void benchLayoutWithPrevious(benchmark::State& state)
{
    const test::Scene scene = test::organScene(1280, 800, 60, 42);
    const IdImage before = test::render(scene), after = test::render(scene, 0.02);
    const auto requests = test::requestsFor(60, 42, 7);
    const LabelLayout previous = layoutLabels(before, requests);
    for (auto _ : state) {
        const LabelLayout layout = layoutLabels(after, requests, {}, &previous);
        benchmark::DoNotOptimize(layout.labels.data());
    }
}
BENCHMARK(benchLayoutWithPrevious)->Unit(benchmark::kMillisecond);

void benchAnchorsOnly(benchmark::State& state)
{
    const IdImage image = test::render(test::organScene(1280, 800, 60, 42));
    std::vector<std::uint32_t> segments;
    for (std::uint32_t s = 1; s <= 60; ++s)
        segments.push_back(s);
    for (auto _ : state) {
        const auto anchors = findSegmentAnchors(image, segments, 2);
        benchmark::DoNotOptimize(anchors.data());
    }
}
BENCHMARK(benchAnchorsOnly)->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
