#pragma once
// Exact Euclidean distance transforms in linear time (Felzenszwalb & Huttenlocher, "Distance
// transforms of sampled functions": 1D lower envelope of parabolas, per column then per row).
// Distances are squared, in pixels of the image passed in (px^2), between pixel centres. Pixels
// outside the image count as "outside", so a region touching the border has distance 1 there.
#include <cstdint>
#include <vector>

namespace ves {

// 1D squared distance transform of a sampled function: outPx2[i] = min_j ((i - j)^2 + f[j]) over
// j in [0, n). Exact in integers. `f` non-negative; `out` and `f` hold n values; `scratch` is
// resized as needed (pass the same vector to avoid reallocations).
void distanceTransform1d(const std::int64_t* f, int n, std::int64_t* out, std::vector<int>& scratch);

// Per pixel, the squared distance (px^2) to the nearest pixel whose label differs from its own, or
// to the nearest pixel outside the image. This is the per-segment EDT of every label at once:
// for a pixel of label L the nearest non-L pixel is reached inside L's own column and row runs,
// so the column pass is the run length to the run's end (the 1D transform of a 0/inf indicator
// in closed form) and the row pass runs the parabola envelope on each row run of equal labels,
// bounded by zero-cost parabolas just outside the run. Total work O(width * height).
// Pixels with a label >= firstUnmeasuredLabel are not measured (reported as 0); they still count
// as "another label" for their neighbours. Callers use it to skip background and tissue that
// gets no label.
std::vector<std::uint32_t> squaredDistanceToOtherLabel(const std::vector<std::uint32_t>& labels, int width, int height,
                                                       std::uint32_t firstUnmeasuredLabel = 0xffffffffu);

// Binary mask version: per pixel, the squared distance (px^2) to the nearest pixel with
// inside == 0 or outside the image; 0 where inside == 0.
std::vector<std::uint32_t> squaredDistanceToOutside(const std::vector<std::uint8_t>& inside, int width, int height);

} // namespace ves
