// The field's markings and goal posts as geometry, from FieldDimensions: straight lines
// and the centre circle at the lines' centres (as the simulator paints them), the
// penalty and centre marks, the four posts' foot points; exact distance to the nearest
// marking and points sampled along the markings.
#pragma once

#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Perception/GoalPercept.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace tessera
{
/** A straight marking, from one end of its centre line to the other (field frame, m). */
struct FieldLine
{
  Eigen::Vector2f from = Eigen::Vector2f::Zero();
  Eigen::Vector2f to = Eigen::Vector2f::Zero();
};

/** A goal post's foot point and which post of its goal it is, seen from the field. */
struct FieldPost
{
  Eigen::Vector2f position = Eigen::Vector2f::Zero();
  PostSide side = PostSide::unknown;
  bool opponentGoal = true; // the goal at +x
};

/** Half the size of the penalty and centre marks' crosses (rules: 0.1 m crosses). */
constexpr float markHalfSize = 0.05f;

/** x of the goal posts' centres: their field-side faces flush with the goal line's field-side edge.
 */
inline float goalPostCentreX(const FieldDimensions& f)
{
  return f.halfLength() - f.lineWidth + f.goalPostRadius;
}

/** Distance from p to the segment a-b. */
/** Whether two fields have the same markings and posts, so that a model of one serves the other. */
bool sameGeometry(const FieldDimensions& a, const FieldDimensions& b);

float distanceToSegment(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b);

struct FieldModel
{
  std::vector<FieldLine> lines; // every straight marking, marks' bars included
  float circleRadius = 0.f;     // centre circle around the origin, at the line's centre
  // Opponent goal (+x): left (+y), right (-y); own goal (-x): left (-y), right (+y).
  std::array<FieldPost, 4> posts;
  float carpetHalfLength = 0.f, carpetHalfWidth = 0.f;

  explicit FieldModel(const FieldDimensions& field);

  /** Exact distance from a field point to the nearest marking's centre line. */
  float distanceToMarkings(const Eigen::Vector2f& point) const;
  /** The point of the markings' centre lines nearest to a field point (at distanceToMarkings from it). */
  Eigen::Vector2f nearestMarkingPoint(const Eigen::Vector2f& point) const;

  /** Points along every marking (straight ones with their ends), about `spacing` apart. */
  struct Sample
  {
    Eigen::Vector2f point;
    int line; // index into lines, or -1 on the centre circle
  };
  std::vector<Sample> sample(float spacing) const;

  /** Whether a point lies on the carpet (field plus border strip). */
  bool onCarpet(const Eigen::Vector2f& point) const
  {
    return std::abs(point.x()) <= carpetHalfLength && std::abs(point.y()) <= carpetHalfWidth;
  }
};
} // namespace tessera
