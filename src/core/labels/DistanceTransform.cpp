#include "core/labels/DistanceTransform.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ves {

void distanceTransform1d(const std::int64_t* f, int n, std::int64_t* out, std::vector<int>& scratch)
{
    if (n <= 0)
        return;
    // Envelope parabola apexes in increasing position. Breakpoints between consecutive parabolas
    // a < b lie at s(a, b) = (F(b) - F(a)) / (2 (b - a)), F(q) = f[q] + q^2; they are compared by
    // cross-multiplication so the envelope is exact (no floating point).
    scratch.resize(static_cast<std::size_t>(n));
    int* v = scratch.data();
    const auto big = [f](int q) { return f[q] + static_cast<std::int64_t>(q) * q; };
    int k = 0;
    v[0] = 0;
    for (int q = 1; q < n; ++q) {
        const std::int64_t fq = big(q);
        while (k >= 1) {
            const int a = v[k - 1], b = v[k];
            // Parabola b is hidden when s(b, q) <= s(a, b).
            if ((fq - big(b)) * (b - a) <= (big(b) - big(a)) * (q - b))
                --k;
            else
                break;
        }
        v[++k] = q;
    }
    int j = 0;
    for (int x = 0; x < n; ++x) {
        const auto eval = [f, x](int q) { return f[q] + static_cast<std::int64_t>(x - q) * (x - q); };
        while (j < k && eval(v[j + 1]) <= eval(v[j]))
            ++j;
        out[x] = eval(v[j]);
    }
}

namespace {

template <typename Label>
std::vector<std::uint32_t> runDistanceTransform(const std::vector<Label>& labels, int width, int height,
                                                Label firstUnmeasured, const char* caller)
{
    if (width < 0 || height < 0)
        throw std::invalid_argument(std::string(caller) + ": negative size " + std::to_string(width) + " x " +
                                    std::to_string(height));
    const std::size_t w = static_cast<std::size_t>(width);
    if (labels.size() != w * static_cast<std::size_t>(height))
        throw std::invalid_argument(std::string(caller) + ": " + std::to_string(width) + " x " +
                                    std::to_string(height) + " needs " + std::to_string(w * height) + " labels, got " +
                                    std::to_string(labels.size()));
    std::vector<std::uint32_t> result(labels.size(), 0);
    if (labels.empty())
        return result;
    // Column pass: distance (px) to the nearest differing pixel in the same column is the distance
    // to the end of the vertical run of equal labels, + 1; computed with a downward and an upward
    // sweep in row-major order (cache friendly). `column` holds the result per pixel.
    std::vector<std::int32_t> column(labels.size());
    for (std::size_t x = 0; x < w; ++x)
        column[x] = 1;
    for (std::size_t y = 1; y < static_cast<std::size_t>(height); ++y)
        for (std::size_t x = 0; x < w; ++x) {
            const std::size_t i = y * w + x;
            column[i] = labels[i] == labels[i - w] ? column[i - w] + 1 : 1;
        }
    const std::size_t last = (static_cast<std::size_t>(height) - 1) * w;
    for (std::size_t x = 0; x < w; ++x)
        column[last + x] = 1; // the outside is just below
    for (std::size_t y = static_cast<std::size_t>(height) - 1; y-- > 0;)
        for (std::size_t x = 0; x < w; ++x) {
            const std::size_t i = y * w + x;
            column[i] = labels[i] == labels[i + w] ? std::min(column[i], column[i + w] + 1) : 1;
        }
    // Row pass: per run [a, b] of equal labels, the envelope over the run's column distances plus
    // zero-cost parabolas at a - 1 and b + 1 (the differing pixel or the outside beyond the run).
    // Pixels beyond those never win: a zero-cost parabola lies between them and the run.
    std::vector<std::int64_t> f(w + 2), out(w + 2);
    std::vector<int> scratch;
    for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
        const std::size_t row = y * w;
        std::size_t a = 0;
        while (a < w) {
            std::size_t b = a;
            while (b + 1 < w && labels[row + b + 1] == labels[row + a])
                ++b;
            if (labels[row + a] >= firstUnmeasured) {
                a = b + 1;
                continue;
            }
            const std::size_t n = b - a + 3;
            f[0] = 0;
            f[n - 1] = 0;
            for (std::size_t x = a; x <= b; ++x) {
                const std::int64_t c = column[row + x];
                f[x - a + 1] = c * c;
            }
            distanceTransform1d(f.data(), static_cast<int>(n), out.data(), scratch);
            for (std::size_t x = a; x <= b; ++x)
                result[row + x] = static_cast<std::uint32_t>(out[x - a + 1]);
            a = b + 1;
        }
    }
    return result;
}

} // namespace

std::vector<std::uint32_t> squaredDistanceToOtherLabel(const std::vector<std::uint32_t>& labels, int width, int height,
                                                       std::uint32_t firstUnmeasuredLabel)
{
    return runDistanceTransform(labels, width, height, firstUnmeasuredLabel, "squaredDistanceToOtherLabel");
}

std::vector<std::uint32_t> squaredDistanceToOutside(const std::vector<std::uint8_t>& inside, int width, int height)
{
    std::vector<std::uint8_t> binary(inside.size());
    for (std::size_t i = 0; i < inside.size(); ++i)
        binary[i] = inside[i] != 0;
    std::vector<std::uint32_t> result =
        runDistanceTransform(binary, width, height, std::uint8_t{2}, "squaredDistanceToOutside");
    for (std::size_t i = 0; i < inside.size(); ++i)
        if (!binary[i])
            result[i] = 0;
    return result;
}

} // namespace ves
