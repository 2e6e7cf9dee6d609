#pragma once
// Frame timing shared by the bench sections: medians, the orbiting frame-time measurement and
// interleaved rounds. Times are wall-clock milliseconds, or with setBenchCpuTime(true) the CPU
// time of the whole process (every llvmpipe thread summed): the work a frame takes, which a busy
// shared machine disturbs far less than the wall clock.
#include <cstddef>
#include <functional>
#include <vector>

#include "core/model/Scene.hpp"
#include "render/VolumeRenderer.hpp"
#include "tools/OffscreenTarget.hpp"

namespace ves {

// Set once from the options, before any measurement (--cpu-time).
void setBenchCpuTime(bool cpuTime);
double median(std::vector<double> v); // 0 for none
// Milliseconds per frame, median over `frames` frames orbiting 360 degrees about world z (two
// warm-up frames excluded, glFinish around each).
double frameTimeMs(VolumeRenderer& renderer, Scene scene, OffscreenTarget& target, int frames,
                   const RenderOptions& options = {});
// Each case measured once per round, rounds interleaved, so that a burst of load on the shared
// machine hits every case alike; per case the median over rounds.
std::vector<double> interleaved(int rounds, std::size_t cases, const std::function<double(std::size_t)>& measure);

} // namespace ves
