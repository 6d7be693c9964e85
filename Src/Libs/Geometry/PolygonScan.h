// Scan conversion of a polygon into image rows: which pixels a tile's quad covers.
// A pixel belongs to the polygon if its centre (i + 0.5, j + 0.5) is inside by the
// even-odd rule, with half-open edges (a centre exactly on a left or top edge is in, on
// a right or bottom edge is out), so that tiles sharing an edge share no pixel. Corners
// are first snapped to 1/256 pixel; all further arithmetic is exact (64-bit integers),
// so the result does not depend on floating-point rounding.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace tessera
{
constexpr int polygonSubpixels = 256; // corners are snapped to 1/polygonSubpixels pixel
constexpr std::size_t maxPolygonCorners = 16;

/** A corner coordinate in 1/256 pixels; coordinates are clamped to +-1e6 pixels first. */
inline std::int64_t toPolygonFixedPoint(float coordinate)
{
  const float clamped = std::clamp(coordinate, -1e6f, 1e6f); // NaN stays NaN and becomes 0 below
  return clamped == clamped ? std::llround(static_cast<double>(clamped) * polygonSubpixels) : 0;
}

/**
 * Calls span(row, begin, end) for each image row with the covered pixels [begin, end),
 * clipped to a width x height image; rows in increasing order, spans left to right.
 */
template <typename SpanFunction>
void scanPolygon(std::span<const Eigen::Vector2f> corners, int width, int height, SpanFunction&& span)
{
  constexpr std::int64_t s = polygonSubpixels;
  const std::size_t n = corners.size();
  if(n < 3 || width <= 0 || height <= 0)
    return;
  if(n > maxPolygonCorners)
    throw std::invalid_argument("scanPolygon: at most " + std::to_string(maxPolygonCorners) + " corners");

  struct Edge
  {
    std::int64_t xLow, yLow, dx, dy; // from the lower end (smaller y), dy > 0
  };
  std::array<Edge, maxPolygonCorners> edges;
  std::size_t edgeCount = 0;
  std::int64_t minY = INT64_MAX, maxY = INT64_MIN;
  for(std::size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector2f& a = corners[k];
    const Eigen::Vector2f& b = corners[(k + 1) % n];
    std::int64_t xa = toPolygonFixedPoint(a.x()), ya = toPolygonFixedPoint(a.y());
    std::int64_t xb = toPolygonFixedPoint(b.x()), yb = toPolygonFixedPoint(b.y());
    minY = std::min(minY, ya);
    maxY = std::max(maxY, ya);
    if(ya == yb)
      continue; // a horizontal edge never crosses a row centre under the half-open rule
    if(ya > yb)
    {
      std::swap(xa, xb);
      std::swap(ya, yb);
    }
    edges[edgeCount++] = {xa, ya, xb - xa, yb - ya};
  }

  // ceil(num / den) for den > 0.
  const auto ceilDiv = [](std::int64_t num, std::int64_t den)
  { return num >= 0 ? (num + den - 1) / den : -((-num) / den); };
  // Rows whose centre r * s + s / 2 lies in [minY, maxY).
  const int firstRow = static_cast<int>(std::clamp<std::int64_t>(ceilDiv(minY - s / 2, s), 0, height));
  const int endRow = static_cast<int>(std::clamp<std::int64_t>(ceilDiv(maxY - s / 2, s), 0, height));
  std::array<std::int64_t, maxPolygonCorners> crossings;
  for(int row = firstRow; row < endRow; ++row)
  {
    const std::int64_t centreY = row * s + s / 2;
    std::size_t count = 0;
    for(std::size_t k = 0; k < edgeCount; ++k)
    {
      const Edge& e = edges[k];
      if(centreY < e.yLow || centreY >= e.yLow + e.dy)
        continue;
      // The edge crosses the row at x = xLow + dx * (centreY - yLow) / dy; the first pixel
      // whose centre is at or right of it is ceil((x - s / 2) / s).
      const std::int64_t num = (e.xLow - s / 2) * e.dy + e.dx * (centreY - e.yLow);
      const std::int64_t pixel = ceilDiv(num, e.dy * s);
      std::size_t at = count++;
      for(; at > 0 && crossings[at - 1] > pixel; --at)
        crossings[at] = crossings[at - 1];
      crossings[at] = pixel;
    }
    for(std::size_t k = 0; k + 1 < count; k += 2)
    {
      const int begin = static_cast<int>(std::clamp<std::int64_t>(crossings[k], 0, width));
      const int end = static_cast<int>(std::clamp<std::int64_t>(crossings[k + 1], 0, width));
      if(begin < end)
        span(row, begin, end);
    }
  }
}
} // namespace tessera
