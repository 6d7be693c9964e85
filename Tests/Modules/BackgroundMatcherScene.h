// A synthetic world for the background matcher's tests and benchmarks: a circular wall
// of distinct histograms, and what a robot at a true pose sees in the tiles it projects
// from its (possibly wrong) pose estimate. The view is computed by casting rays against
// the circle, independently of the matcher's own geometry.
#pragma once

#include "Libs/Math/Angle.h"
#include "Libs/Math/Pose2f.h"
#include "Modules/Modeling/BackgroundMatcher/BackgroundModelFile.h"
#include "Representations/Configuration/BackgroundWall.h"
#include "Representations/Modeling/BackgroundModel.h"
#include "Representations/Perception/BackgroundTiles.h"
#include "Representations/Perception/TileHistograms.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace tessera::test
{
/** A circle of `columns` tiles a row around the field centre; column c spans [c, c+1) * 360/columns degrees. */
inline BackgroundWall circularWall(int columns, int rows = 2, float radius = 5.f)
{
  BackgroundWall wall;
  wall.rows = rows;
  wall.columns = columns;
  const float step = 2.f * pi / static_cast<float>(columns);
  for(int row = 0; row < rows; ++row)
    for(int c = 0; c < columns; ++c)
    {
      WallTile tile;
      tile.index = row * columns + c;
      tile.row = row;
      tile.column = c;
      const float bottom = 0.3f + 0.5f * static_cast<float>(row), top = bottom + 0.5f;
      const float a0 = step * static_cast<float>(c), a1 = a0 + step;
      auto at = [&](float a, float z) { return Eigen::Vector3f(radius * std::cos(a), radius * std::sin(a), z); };
      // Seen from the field, counter-clockwise columns run from right to left.
      tile.corners = {at(a1, bottom), at(a0, bottom), at(a0, top), at(a1, top)};
      tile.centre = at(0.5f * (a0 + a1), 0.5f * (bottom + top));
      wall.tiles.push_back(tile);
    }
  return wall;
}

/** A peaked random histogram: a background of few dominant colours, distinct from tile to tile. */
inline ColourHistogram randomHistogram(std::mt19937& random, float pixels = 400.f)
{
  std::uniform_real_distribution<float> uniform(0.f, 1.f);
  ColourHistogram histogram;
  float sum = 0.f;
  for(float& bin : histogram.bins)
  {
    const float u = uniform(random);
    bin = u * u * u * u;
    sum += bin;
  }
  for(float& bin : histogram.bins)
    bin /= sum;
  histogram.pixelCount = pixels;
  return histogram;
}

/** The true background: one distinct histogram a wall tile. */
inline std::vector<ColourHistogram> randomBackground(const BackgroundWall& wall, unsigned seed)
{
  std::mt19937 random(seed);
  std::vector<ColourHistogram> background;
  for(int i = 0; i < wall.size(); ++i)
    background.push_back(randomHistogram(random));
  return background;
}

/** A fully learned model of that background. */
inline BackgroundModel learnedModel(const BackgroundWall& wall, const std::vector<ColourHistogram>& background)
{
  BackgroundModel model = emptyBackgroundModel(wall);
  for(std::size_t i = 0; i < background.size(); ++i)
  {
    model.tiles[i].histogram = background[i];
    model.tiles[i].timesSeen = 10;
    model.tiles[i].learned = true;
  }
  return model;
}

struct View
{
  BackgroundTiles tiles;
  TileHistograms histograms;
};

/**
 * What the robot sees: the tiles whose centres lie within half the field of view of the
 * estimate's heading (as the TileProjector would project them from `estimate`), ordered
 * by bearing, each with the histogram of the wall tile that the ray from the TRUE pose at
 * that bearing hits on the circle.
 */
inline View see(const BackgroundWall& wall, const std::vector<ColourHistogram>& background, const Pose2f& estimate,
                const Pose2f& truth, float fieldOfView = degToRad(60.f), float radius = 5.f)
{
  View view;
  view.tiles.isValid = view.histograms.isValid = true;
  view.tiles.robotPose = estimate;
  for(const WallTile& tile : wall.tiles)
  {
    const Eigen::Vector2f towards = tile.centre.head<2>() - estimate.translation;
    const float bearing = normalizeAngle(std::atan2(towards.y(), towards.x()) - estimate.rotation);
    if(std::abs(bearing) > 0.5f * fieldOfView)
      continue;
    VisibleTile visible;
    visible.index = tile.index;
    visible.row = tile.row;
    visible.column = tile.column;
    visible.bearing = bearing;
    visible.distance = towards.norm();
    view.tiles.tiles.push_back(visible);
  }
  std::stable_sort(view.tiles.tiles.begin(), view.tiles.tiles.end(),
                   [](const VisibleTile& a, const VisibleTile& b) { return a.bearing < b.bearing; });
  for(const VisibleTile& visible : view.tiles.tiles)
  {
    // Ray p + t u, |p + t u| = radius, t > 0.
    const float heading = truth.rotation + visible.bearing;
    const Eigen::Vector2f u(std::cos(heading), std::sin(heading));
    const Eigen::Vector2f& p = truth.translation;
    const float b = p.dot(u), c = p.squaredNorm() - radius * radius;
    const Eigen::Vector2f hit = p + (-b + std::sqrt(b * b - c)) * u;
    float angle = std::atan2(hit.y(), hit.x());
    if(angle < 0.f)
      angle += 2.f * pi;
    const int column =
        std::min(wall.columns - 1, static_cast<int>(angle / (2.f * pi / static_cast<float>(wall.columns))));
    view.histograms.histograms.push_back(background[static_cast<std::size_t>(visible.row * wall.columns + column)]);
  }
  return view;
}

/** A histogram of `pixels` pixels drawn from `truth`: unbiased, with multinomial noise. */
inline ColourHistogram sampled(const ColourHistogram& truth, int pixels, std::mt19937& random)
{
  std::discrete_distribution<int> colour(truth.bins.begin(), truth.bins.end());
  ColourHistogram histogram;
  for(int i = 0; i < pixels; ++i)
    histogram.bins[static_cast<std::size_t>(colour(random))] += 1.f;
  for(float& bin : histogram.bins)
    bin /= static_cast<float>(pixels);
  histogram.pixelCount = static_cast<float>(pixels);
  return histogram;
}
} // namespace tessera::test
