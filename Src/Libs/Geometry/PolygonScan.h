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

  // ceil(num / den) and floor(num / den) for den > 0.
  const auto ceilDiv = [](std::int64_t num, std::int64_t den)
  { return num >= 0 ? (num + den - 1) / den : -((-num) / den); };
  const auto floorDiv = [&](std::int64_t num, std::int64_t den) { return -ceilDiv(-num, den); };

  // An edge crosses the centre line of row r (y = r * s + s / 2) at x = xLow + dx * (y - yLow) / dy;
  // the first pixel whose centre is at or right of it is ceil(num / den) with num = (xLow - s / 2) * dy
  // + dx * (y - yLow) and den = dy * s. From row to row num grows by dx * s, so the crossing is
  // stepped exactly in integers, Bresenham-like: pixel = ceil(num / den) and error = pixel * den - num
  // in [0, den), with dx * s = pixelStep * den + errorStep, 0 <= errorStep < den. No division per row.
  struct Edge
  {
    int firstRow, endRow; // the rows whose centre lies in [yLow, yHigh), clipped to the image
    std::int64_t pixel, error, den, pixelStep, errorStep;
  };
  std::array<Edge, maxPolygonCorners> edges;
  std::size_t edgeCount = 0;
  // Rows whose centre r * s + s / 2 lies in [low, high).
  const auto rowsFrom = [&](std::int64_t y)
  { return static_cast<int>(std::clamp<std::int64_t>(ceilDiv(y - s / 2, s), 0, height)); };
  int firstRow = height, endRow = 0;
  for(std::size_t k = 0; k < n; ++k)
  {
    const Eigen::Vector2f& a = corners[k];
    const Eigen::Vector2f& b = corners[(k + 1) % n];
    std::int64_t xa = toPolygonFixedPoint(a.x()), ya = toPolygonFixedPoint(a.y());
    std::int64_t xb = toPolygonFixedPoint(b.x()), yb = toPolygonFixedPoint(b.y());
    if(ya == yb)
      continue; // a horizontal edge never crosses a row centre under the half-open rule
    if(ya > yb)
    {
      std::swap(xa, xb);
      std::swap(ya, yb);
    }
    Edge e;
    e.firstRow = rowsFrom(ya);
    e.endRow = rowsFrom(yb);
    if(e.firstRow >= e.endRow)
      continue; // crosses no row centre of the image
    const std::int64_t dx = xb - xa, dy = yb - ya;
    e.den = dy * s;
    const std::int64_t num = (xa - s / 2) * dy + dx * (std::int64_t{e.firstRow} * s + s / 2 - ya);
    e.pixel = ceilDiv(num, e.den);
    e.error = e.pixel * e.den - num;
    e.pixelStep = floorDiv(dx * s, e.den);
    e.errorStep = dx * s - e.pixelStep * e.den;
    firstRow = std::min(firstRow, e.firstRow);
    endRow = std::max(endRow, e.endRow);
    edges[edgeCount++] = e;
  }

  std::array<std::int64_t, maxPolygonCorners> crossings;
  for(int row = firstRow; row < endRow; ++row)
  {
    std::size_t count = 0;
    for(std::size_t k = 0; k < edgeCount; ++k)
    {
      Edge& e = edges[k];
      if(row < e.firstRow || row >= e.endRow)
        continue;
      const std::int64_t pixel = e.pixel;
      e.pixel += e.pixelStep;
      e.error -= e.errorStep;
      if(e.error < 0)
      {
        e.error += e.den;
        ++e.pixel;
      }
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
