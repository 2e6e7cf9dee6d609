#pragma once
// Convex hulls on integer points (exact: 64-bit cross products).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace ves {

// Andrew's monotone chain. Returns the hull vertices without repetition and without collinear
// vertices, counter-clockwise in a y-up frame (so clockwise on screen, where y points down),
// starting at the lexicographically smallest (x, then y) point. Degenerate inputs: empty -> empty,
// all points equal -> that point, all points collinear -> the two extreme points.
std::vector<glm::ivec2> convexHull(std::vector<glm::ivec2> points);

// Hull of the foreground of a `width` x `height` mask (row-major, row 0 = top, non-zero =
// foreground) in pixel-corner coordinates (full-res px): pixel (x, y) is the square
// [x, x + 1] x [y, y + 1], and the hull contains every foreground pixel entirely. Only the leftmost
// and rightmost foreground pixel of each row contribute (their outer corners), which is enough
// because every other pixel of the row lies between them. Empty foreground -> empty hull.
// Throws std::invalid_argument when the sizes do not match.
std::vector<glm::ivec2> foregroundHullPx(const std::vector<std::uint8_t>& foreground, int width, int height);

} // namespace ves
