#include "Libs/Matching/OrientationDensity.h"

#include "Libs/Math/Angle.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tessera
{
int orientationBin(float orientation)
{
  const int bin = static_cast<int>(std::lround(radToDeg(orientation))) % orientationBins;
  return bin < 0 ? bin + orientationBins : bin;
}

float binOrientation(int bin)
{
  return normalizeAngle(degToRad(static_cast<float>(bin)));
}

namespace
{
/** Unit vectors of the bin centres; computed once, never changed. */
const std::array<Eigen::Vector2f, orientationBins>& binDirections()
{
  static const std::array<Eigen::Vector2f, orientationBins> directions = []
  {
    std::array<Eigen::Vector2f, orientationBins> result;
    for(int b = 0; b < orientationBins; ++b)
      result[static_cast<std::size_t>(b)] = {static_cast<float>(std::cos(b * std::numbers::pi / 180.0)),
                                             static_cast<float>(std::sin(b * std::numbers::pi / 180.0))};
    return result;
  }();
  return directions;
}

/** Degrees from bin b's centre to `orientationDeg` (any range), in [0, 180]. */
float degreesFromBin(int b, float orientationDeg)
{
  const float difference = static_cast<float>(b) - orientationDeg;
  return std::abs(difference - 360.f * std::floor((difference + 180.f) / 360.f));
}
} // namespace

std::vector<float> impliedOrientations(std::span<const Eigen::Vector2f> directions, int columns,
                                       std::span<const int> ringIndices, std::span<const float> bearings,
                                       std::span<const int> matchedColumns)
{
  const std::size_t n = ringIndices.size();
  if(bearings.size() != n || columns <= 0 || directions.size() % static_cast<std::size_t>(columns) ||
     (!matchedColumns.empty() && matchedColumns.size() != n * static_cast<std::size_t>(columns)))
    throw std::invalid_argument("impliedOrientations: " + std::to_string(n) + " tiles, " +
                                std::to_string(bearings.size()) + " bearings, " + std::to_string(directions.size()) +
                                " directions, " + std::to_string(matchedColumns.size()) + " matches for " +
                                std::to_string(columns) + " columns");
  // Rotating a tile's direction by -bearing gives the robot's heading that the match implies:
  // each observed tile's heading at every column of its row, computed once in a loop the
  // compiler makes SIMD; the offsets then only add them up, tile by tile.
  const std::size_t rowLength = static_cast<std::size_t>(columns);
  // Written in full before they are read: left uninitialized (zeroing them would cost as much again).
  const std::unique_ptr<float[]> headingX = std::make_unique_for_overwrite<float[]>(n * rowLength);
  const std::unique_ptr<float[]> headingY = std::make_unique_for_overwrite<float[]>(n * rowLength);
  std::vector<int> column0(n);
  for(std::size_t j = 0; j < n; ++j)
  {
    const float c = std::cos(bearings[j]), s = std::sin(bearings[j]);
    const Eigen::Vector2f* const row =
        directions.data() + static_cast<std::size_t>(ringIndices[j] / columns) * rowLength;
    float* const x = headingX.get() + j * rowLength;
    float* const y = headingY.get() + j * rowLength;
    for(std::size_t column = 0; column < rowLength; ++column)
    {
      x[column] = c * row[column].x() + s * row[column].y();
      y[column] = c * row[column].y() - s * row[column].x();
    }
    column0[j] = ringIndices[j] % columns;
  }
  auto heading = [&](std::size_t j, int column) -> Eigen::Vector2f
  {
    const std::size_t at = j * rowLength + static_cast<std::size_t>(column);
    return {headingX[at], headingY[at]};
  };

  std::vector<float> orientations(static_cast<std::size_t>(columns));
  for(int d = 0; d < columns; ++d)
  {
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    if(!matchedColumns.empty())
      for(std::size_t j = 0; j < n; ++j)
        if(const int column = matchedColumns[static_cast<std::size_t>(d) * n + j]; column >= 0)
          sum += heading(j, column);
    if(sum.isZero())
      for(std::size_t j = 0; j < n; ++j)
      {
        const int column = column0[j] + d;
        sum += heading(j, column >= columns ? column - columns : column);
      }
    orientations[static_cast<std::size_t>(d)] = std::atan2(sum.y(), sum.x());
  }
  return orientations;
}

void interpolateAroundCircle(std::span<const float> orientations, std::span<const float> values, OrientationBins& bins)
{
  const std::size_t n = orientations.size();
  if(n == 0 || values.size() != n)
    throw std::invalid_argument("interpolateAroundCircle: " + std::to_string(n) + " points, " +
                                std::to_string(values.size()) + " values");
  constexpr float uncovered = -1.f;
  bins.fill(uncovered);
  if(n == 1)
  {
    bins.fill(values[0]);
    return;
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = (i + 1) % n;
    // Along the shorter arc, from its counter-clockwise-first end.
    const float step = normalizeAngle(orientations[k] - orientations[i]);
    const bool forwards = step >= 0.f;
    const float startDeg = radToDeg(forwards ? orientations[i] : orientations[k]);
    const float lengthDeg = radToDeg(std::abs(step));
    const float startValue = forwards ? values[i] : values[k];
    const float endValue = forwards ? values[k] : values[i];
    // A little slack, so that rounding never leaves a bin between two arcs uncovered.
    constexpr float slackDeg = 1e-3f;
    for(int b = static_cast<int>(std::ceil(startDeg - slackDeg));
        static_cast<float>(b) <= startDeg + lengthDeg + slackDeg; ++b)
    {
      const float t = lengthDeg > 0.f ? std::clamp((static_cast<float>(b) - startDeg) / lengthDeg, 0.f, 1.f) : 0.f;
      const int wrapped = b < 0 ? b + orientationBins : b >= orientationBins ? b - orientationBins : b;
      float& bin = bins[static_cast<std::size_t>(wrapped)];
      bin = std::max(bin, startValue + t * (endValue - startValue));
    }
  }
  // Only if points step backwards can bins stay uncovered; they get the least evidence seen.
  const float least = *std::min_element(values.begin(), values.end());
  for(float& bin : bins)
    if(bin == uncovered)
      bin = least;
}

OrientationBins orientationDensity(std::span<const float> offsetCosts, float temperature,
                                   std::span<const float> orientationsAtEstimate,
                                   std::span<const float> orientationsAtMirror, float estimatedOrientation)
{
  if(offsetCosts.empty() || !(temperature > 0.f))
    throw std::invalid_argument("orientationDensity: " + std::to_string(offsetCosts.size()) + " offsets, temperature " +
                                std::to_string(temperature) + " (must be > 0)");
  const float least = *std::min_element(offsetCosts.begin(), offsetCosts.end());
  std::vector<float> likelihoods(offsetCosts.size());
  for(std::size_t d = 0; d < offsetCosts.size(); ++d)
    likelihoods[d] = std::exp(-(offsetCosts[d] - least) / temperature);

  OrientationBins atEstimate, atMirror, density;
  interpolateAroundCircle(orientationsAtEstimate, likelihoods, atEstimate);
  interpolateAroundCircle(orientationsAtMirror, likelihoods, atMirror);
  const Eigen::Vector2f estimated(std::cos(estimatedOrientation), std::sin(estimatedOrientation));
  for(int b = 0; b < orientationBins; ++b)
  {
    const float weight = 0.5f * (1.f + binDirections()[static_cast<std::size_t>(b)].dot(estimated));
    const std::size_t i = static_cast<std::size_t>(b);
    density[i] = weight * atEstimate[i] + (1.f - weight) * atMirror[i];
  }
  normalize(density);
  return density;
}

void normalize(OrientationBins& bins)
{
  const float sum = std::accumulate(bins.begin(), bins.end(), 0.f);
  if(!(sum > 0.f) || !std::isfinite(sum))
    bins.fill(1.f / orientationBins);
  else
    for(float& bin : bins)
      bin /= sum;
}

float peakOrientation(const OrientationBins& density)
{
  return binOrientation(static_cast<int>(std::max_element(density.begin(), density.end()) - density.begin()));
}

float mirroredProbability(const OrientationBins& density, float orientation, float window)
{
  const float windowDeg = radToDeg(std::min(window, pi / 2.f));
  // How much of a one-degree bin at `distance` degrees lies within the window.
  auto inside = [windowDeg](float distanceDeg) { return std::clamp(windowDeg - distanceDeg + 0.5f, 0.f, 1.f); };
  float near = 0.f, opposite = 0.f;
  const float orientationDeg = radToDeg(orientation);
  for(int b = 0; b < orientationBins; ++b)
  {
    const float distanceDeg = degreesFromBin(b, orientationDeg);
    near += inside(distanceDeg) * density[static_cast<std::size_t>(b)];
    opposite += inside(180.f - distanceDeg) * density[static_cast<std::size_t>(b)];
  }
  return near + opposite > 0.f ? opposite / (near + opposite) : 0.5f;
}

float informativeness(const OrientationBins& density)
{
  float entropy = 0.f;
  for(const float p : density)
    if(p > 0.f)
      entropy -= p * std::log(p);
  return std::clamp(1.f - entropy / std::log(static_cast<float>(orientationBins)), 0.f, 1.f);
}
} // namespace tessera
