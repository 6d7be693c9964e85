// Provides the LinePercept from the Image, the ColourTable, the FieldBoundary and the
// CameraMatrix. Field lines are white runs with green on both sides, on vertical
// scanlines (lines across the view) and horizontal ones (lines along it), below the field
// boundary and below whatever stands on the field there, and a margin beside it. Each run's two edges are
// projected to the ground; a run wider there than a line can be is no line, and the
// point is the middle between the edges. From the points, long straight segments, the
// centre circle (known radius) and then the shorter segments are found by RANSAC with a
// seed of its own, so that the same image always gives the same segments.
#pragma once

#include "Framework/Module.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/CameraInfo.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ColourTable.h"
#include "Representations/Perception/FieldBoundary.h"
#include "Representations/Perception/LinePercept.h"

#include <Eigen/Core>
#include <random>
#include <vector>

namespace tessera
{
struct LinePerceptorParameters
{
  int columnStep = 8;          // pixels between vertical scanlines
  int rowStep = 8;             // pixels between horizontal scanlines
  int greenSearch = 2;         // pixels beside a white run within which green must follow
  float maxWidthFactor = 3.f;  // a run may be this many line widths wide on the ground ...
  float pixelAllowance = 1.5f; // ... plus this many of its pixels' ground lengths
  float maxDistance = 5.f;     // m: points farther away are too inaccurate to report
  float obstacleMargin =
      0.08f; // m: no points this close beside where an obstacle stands (a robot's toes look like lines)
  // RANSAC
  int iterations = 200;
  unsigned seed = 1;
  float inlierDistance = 0.04f; // m from a line (or the circle)
  int minSegmentPoints = 5;
  float minSegmentLength = 0.25f; // m
  float maxPointGap = 0.5f;       // m between neighbouring points of one segment
  int maxSegments = 8;
  int minCirclePoints = 10;
  float minCircleBend = 0.02f; // m: the circle's points must deviate at least this much (rms) from a straight line
  float circleRadiusTolerance =
      0.2f;                      // relative: a circle fitted to them with a free radius must have about the circle's
  float maxStraightShare = 0.8f; // of the circle's points, two straight lines may explain at most this share

  /** Steps and iterations >= 1, point counts enough for a line or circle, lengths and shares >= 0. */
  void validate() const;
};
TESSERA_SERIALIZE(LinePerceptorParameters, columnStep, rowStep, greenSearch, maxWidthFactor, pixelAllowance,
                  maxDistance, obstacleMargin, iterations, seed, inlierDistance, minSegmentPoints, minSegmentLength,
                  maxPointGap, maxSegments, minCirclePoints, minCircleBend, circleRadiusTolerance, maxStraightShare)

class LinePerceptor : public Module
{
  Requires<Image> image{this};
  Requires<CameraInfo> cameraInfo{this};
  Requires<CameraMatrix> cameraMatrix{this};
  Requires<ColourTable> colourTable{this};
  Requires<FieldBoundary> fieldBoundary{this};
  Requires<FieldDimensions> fieldDimensions{this};
  Provides<LinePercept> linePercept{this};
  Parameters<LinePerceptorParameters> parameters{this};

public:
  void update() override;

private:
  ColourClass at(int x, int y) const;
  /** Is there green within greenSearch pixels from (x, y) on in direction (dx, dy)? */
  bool greenFollows(int x, int y, int dx, int dy) const;
  /** Adds the point between the ground points of a run's edges (pixels), if the run is as wide as a line there. */
  void addRun(const Eigen::Vector2f& edgeA, const Eigen::Vector2f& edgeB, int pixels);
  void scanColumns();
  void scanRows();
  std::vector<float> obstacleRadius; // per row: the obstacle margin in pixels

  void findCircle(std::vector<Eigen::Vector2f>& points, std::mt19937& random);
  /**
   * Segments at least minLength long, by RANSAC, from points (which are used up); the
   * points of no such segment go to `left`, if given.
   */
  void findSegments(std::vector<Eigen::Vector2f>& points, std::mt19937& random, float minLength,
                    std::vector<Eigen::Vector2f>* left);
};
} // namespace tessera
