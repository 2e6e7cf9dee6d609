#include "tools/BenchTiming.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>

#include <epoxy/gl.h>

namespace ves {

namespace {

bool g_cpuTime = false;

double nowMs()
{
    if (!g_cpuTime)
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

} // namespace

void setBenchCpuTime(bool cpuTime)
{
    g_cpuTime = cpuTime;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double frameTimeMs(VolumeRenderer& renderer, Scene scene, OffscreenTarget& target, int frames,
                   const RenderOptions& options)
{
    const Camera start = scene.camera;
    std::vector<double> ms;
    for (int f = 0; f < frames + 2; ++f) {
        scene.camera = start;
        scene.camera.orbit({0, 0, 1}, 360.0 * f / std::max(frames, 1));
        glFinish();
        const double t0 = nowMs();
        renderer.render(scene, target.target(), options);
        glFinish();
        if (f >= 2)
            ms.push_back(nowMs() - t0);
    }
    return median(ms);
}

std::vector<double> interleaved(int rounds, std::size_t cases, const std::function<double(std::size_t)>& measure)
{
    std::vector<std::vector<double>> samples(cases);
    for (int r = 0; r < rounds; ++r)
        for (std::size_t c = 0; c < cases; ++c)
            samples[c].push_back(measure(c));
    std::vector<double> out;
    for (const std::vector<double>& v : samples)
        out.push_back(median(v));
    return out;
}

} // namespace ves
