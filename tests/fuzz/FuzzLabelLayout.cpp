// Fuzz target: label layout (layoutLabels) on a small ID image, settings and label requests decoded
// from the bytes, then a second frame (the image shifted by up to a pixel) with the first layout as
// the previous one. Every input is valid by construction, so layoutLabels must not throw, and every
// result must pass checkLabelLayout with each anchor a pixel of its own segment.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <unordered_set>
#include <vector>

#include "FuzzCheck.hpp"
#include "core/labels/LabelLayout.hpp"
#include "core/labels/LabelLayoutCheck.hpp"

namespace {

using ves::fuzz::require;

// Reads the input a byte at a time; zeros once it is used up.
class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}
    unsigned next() { return m_pos < m_size ? m_data[m_pos++] : 0u; }
    unsigned next(unsigned modulus) { return next() % modulus; }

private:
    const std::uint8_t* m_data;
    std::size_t m_size;
    std::size_t m_pos = 0;
};

// Segment ids drawn in the image: 1..8 may be requested, 1000 is unlabelled tissue.
std::uint32_t segmentId(unsigned code)
{
    return code == 9 ? 1000u : code;
}

void paint(ves::IdImage& image, int x, int y, std::uint32_t segment, bool foreground)
{
    if (x < 0 || y < 0 || x >= image.width || y >= image.height)
        return;
    const std::size_t i =
        static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x);
    image.segmentIds[i] = segment;
    image.foreground[i] = foreground ? 1 : 0;
}

// Rectangles, ellipses and lines painted in order (later ones on top), then single pixels.
ves::IdImage decodeImage(ByteReader& in)
{
    ves::IdImage image;
    image.width = static_cast<int>(in.next(97));
    image.height = static_cast<int>(in.next(97));
    const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    image.segmentIds.assign(n, 0);
    image.foreground.assign(n, 0);
    const int w = std::max(image.width, 1), h = std::max(image.height, 1);
    const unsigned shapes = in.next(10);
    for (unsigned s = 0; s < shapes; ++s) {
        const unsigned kind = in.next();
        const std::uint32_t segment = segmentId(in.next(10));
        const bool foreground = (kind & 4) == 0; // mostly foreground; background holes too
        const int x0 = static_cast<int>(in.next(static_cast<unsigned>(w)));
        const int y0 = static_cast<int>(in.next(static_cast<unsigned>(h)));
        const int a = static_cast<int>(in.next(static_cast<unsigned>(w)));
        const int b = static_cast<int>(in.next(static_cast<unsigned>(h)));
        switch (kind % 3) {
        case 0: // rectangle x0..x0+a, y0..y0+b
            for (int y = y0; y <= y0 + b; ++y)
                for (int x = x0; x <= x0 + a; ++x)
                    paint(image, x, y, segment, foreground);
            break;
        case 1: // ellipse centred at (x0, y0) with radii a/2, b/2
            for (int y = y0 - b / 2; y <= y0 + b / 2; ++y)
                for (int x = x0 - a / 2; x <= x0 + a / 2; ++x) {
                    const double u = a > 1 ? (x - x0) / (0.5 * a) : 0.0, v = b > 1 ? (y - y0) / (0.5 * b) : 0.0;
                    if (u * u + v * v <= 1.0)
                        paint(image, x, y, segment, foreground);
                }
            break;
        default: { // one-pixel line from (x0, y0) to (a, b)
            const int steps = std::max(std::abs(a - x0), std::abs(b - y0));
            for (int t = 0; t <= steps; ++t)
                paint(image, x0 + (steps ? (a - x0) * t / steps : 0), y0 + (steps ? (b - y0) * t / steps : 0), segment,
                      foreground);
            break;
        }
        }
    }
    const unsigned dots = in.next(16);
    for (unsigned d = 0; d < dots; ++d) {
        const int x = static_cast<int>(in.next(static_cast<unsigned>(w)));
        const int y = static_cast<int>(in.next(static_cast<unsigned>(h)));
        paint(image, x, y, segmentId(in.next(10)), true);
    }
    return image;
}

ves::LabelLayoutSettings decodeSettings(ByteReader& in)
{
    ves::LabelLayoutSettings s;
    if (in.next(4) == 0)
        return s; // the defaults, as the app uses them
    s.minVisibleAreaPx = in.next(80);
    s.boxMarginPx = in.next(9);
    s.hullGapPx = in.next(17);
    s.boxPaddingPx = in.next(5);
    s.viewportPaddingPx = in.next(17);
    s.reductionFactor = 1 + static_cast<int>(in.next(4));
    s.sideHysteresis = in.next(5) * 0.1;
    s.coherenceWeight = in.next(5) * 0.25;
    s.columnHysteresis = in.next(5) * 0.1;
    s.areaHysteresis = in.next(5) * 0.25;
    s.maxUntangleSwaps = static_cast<int>(in.next(201));
    return s;
}

std::vector<ves::LabelRequest> decodeRequests(ByteReader& in)
{
    std::vector<ves::LabelRequest> requests;
    std::unordered_set<std::uint32_t> seen;
    bool selectedTaken = false;
    const unsigned count = in.next(10);
    for (unsigned r = 0; r < count; ++r) {
        ves::LabelRequest q;
        q.segment = segmentId(in.next(11)); // 10 is requested but never drawn
        if (q.segment == 10)
            q.segment = 77;
        q.textSizePx = {static_cast<float>(in.next(120)), static_cast<float>(in.next(24))};
        q.priority = in.next(16) - 4.0;
        q.selected = !selectedTaken && in.next(8) == 0;
        selectedTaken = selectedTaken || q.selected;
        q.caption = "s" + std::to_string(q.segment);
        if (seen.insert(q.segment).second)
            requests.push_back(q);
    }
    return requests;
}

ves::IdImage shifted(const ves::IdImage& image, int dx, int dy)
{
    ves::IdImage out = image;
    std::fill(out.segmentIds.begin(), out.segmentIds.end(), 0u);
    std::fill(out.foreground.begin(), out.foreground.end(), std::uint8_t(0));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const int sx = x - dx, sy = y - dy;
            if (sx < 0 || sy < 0 || sx >= image.width || sy >= image.height)
                continue;
            const std::size_t from =
                static_cast<std::size_t>(sy) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(sx);
            const std::size_t to =
                static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x);
            out.segmentIds[to] = image.segmentIds[from];
            out.foreground[to] = image.foreground[from];
        }
    return out;
}

ves::LabelLayout layoutAndCheck(const ves::IdImage& image, const std::vector<ves::LabelRequest>& requests,
                                const ves::LabelLayoutSettings& settings, const ves::LabelLayout* previous)
{
    ves::LabelLayout layout;
    try {
        layout = ves::layoutLabels(image, requests, settings, previous);
    } catch (const std::exception& e) {
        ves::fuzz::invariantBroken(std::string("layoutLabels threw on a valid input: ") + e.what());
    }
    const std::vector<ves::LayoutViolation> violations = ves::checkLabelLayout(image, layout, settings);
    if (!violations.empty())
        ves::fuzz::invariantBroken("layout violates its guarantees: " + ves::toString(violations.front()));
    std::unordered_set<std::uint32_t> requested;
    for (const ves::LabelRequest& r : requests)
        requested.insert(r.segment);
    for (const ves::PlacedLabel& l : layout.labels) {
        require(requested.count(l.segment) != 0, "a label for a segment nobody asked for");
        const glm::ivec2 p = l.anchorPixel;
        require(p.x >= 0 && p.y >= 0 && p.x < image.width && p.y < image.height, "an anchor outside the image");
        require(ves::inSegment(image, p.x, p.y, l.segment),
                "the anchor of segment " + std::to_string(l.segment) + " is not a pixel of it");
        require(l.anchorPx == glm::dvec2(p) + 0.5, "the dot is not at the centre of the anchor pixel");
    }
    require(layout.labels.size() + layout.dropped.size() == requests.size(),
            "a request is neither placed nor dropped, or both");
    return layout;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    ByteReader in(data, size);
    const ves::IdImage image = decodeImage(in);
    const ves::LabelLayoutSettings settings = decodeSettings(in);
    const std::vector<ves::LabelRequest> requests = decodeRequests(in);
    const ves::LabelLayout first = layoutAndCheck(image, requests, settings, nullptr);
    // The next frame: the view moved by up to a pixel; the first layout guides the second.
    const int dx = static_cast<int>(in.next(3)) - 1, dy = static_cast<int>(in.next(3)) - 1;
    layoutAndCheck(shifted(image, dx, dy), requests, settings, &first);
    return 0;
}
