#include "Tools/Field/FieldModel.h"

#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
bool sameGeometry(const FieldDimensions& a, const FieldDimensions& b)
{
  return a.fieldLength == b.fieldLength && a.fieldWidth == b.fieldWidth && a.borderStripWidth == b.borderStripWidth &&
         a.lineWidth == b.lineWidth && a.centreCircleRadius == b.centreCircleRadius &&
         a.penaltyAreaLength == b.penaltyAreaLength && a.penaltyAreaWidth == b.penaltyAreaWidth &&
         a.goalAreaLength == b.goalAreaLength && a.goalAreaWidth == b.goalAreaWidth &&
         a.penaltyMarkDistance == b.penaltyMarkDistance && a.goalInnerWidth == b.goalInnerWidth &&
         a.goalPostRadius == b.goalPostRadius;
}

float distanceToSegment(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  const Eigen::Vector2f ab = b - a;
  const float lengthSquared = ab.squaredNorm();
  const float t = lengthSquared > 0.f ? std::clamp((p - a).dot(ab) / lengthSquared, 0.f, 1.f) : 0.f;
  return (a + t * ab - p).norm();
}

FieldModel::FieldModel(const FieldDimensions& f)
    : circleRadius(f.centreCircleRadius), carpetHalfLength(f.carpetHalfLength()), carpetHalfWidth(f.carpetHalfWidth())
{
  // Line centres: the painted strips lie inside the outer edges that the dimensions give.
  const float half = 0.5f * f.lineWidth;
  const float x = f.halfLength() - half, y = f.halfWidth() - half;
  auto line = [&](float x0, float y0, float x1, float y1) { lines.push_back({{x0, y0}, {x1, y1}}); };
  line(-x, y, x, y);   // left side line
  line(-x, -y, x, -y); // right side line
  line(-x, -y, -x, y); // own goal line
  line(x, -y, x, y);   // opponent goal line
  line(0.f, -y, 0.f, y);
  for(const float side : {-1.f, 1.f})
  {
    auto area = [&](float length, float width)
    {
      if(length <= 0.f || width <= 0.f)
        return;
      const float front = side * (f.halfLength() - length + half), goal = side * x, w = 0.5f * width - half;
      line(front, -w, front, w);
      line(front, w, goal, w);
      line(front, -w, goal, -w);
    };
    area(f.penaltyAreaLength, f.penaltyAreaWidth);
    area(f.goalAreaLength, f.goalAreaWidth);
    const float mark = side * (f.halfLength() - f.penaltyMarkDistance);
    line(mark - markHalfSize, 0.f, mark + markHalfSize, 0.f);
    line(mark, -markHalfSize, mark, markHalfSize);
  }
  line(-markHalfSize, 0.f, markHalfSize, 0.f); // the centre mark crosses the centre line

  const float px = goalPostCentreX(f), py = f.goalPostY();
  posts = {FieldPost{{px, py}, PostSide::left, true}, FieldPost{{px, -py}, PostSide::right, true},
           FieldPost{{-px, -py}, PostSide::left, false}, FieldPost{{-px, py}, PostSide::right, false}};
}

float FieldModel::distanceToMarkings(const Eigen::Vector2f& point) const
{
  float best = std::abs(point.norm() - circleRadius);
  for(const FieldLine& l : lines)
    best = std::min(best, distanceToSegment(point, l.from, l.to));
  return best;
}

Eigen::Vector2f FieldModel::nearestMarkingPoint(const Eigen::Vector2f& point) const
{
  // The circle's nearest point lies along the ray from its centre (any point of it for the centre itself).
  const float norm = point.norm();
  Eigen::Vector2f best =
      norm > 0.f ? Eigen::Vector2f(point * (circleRadius / norm)) : Eigen::Vector2f(circleRadius, 0.f);
  float bestDistance = std::abs(norm - circleRadius);
  for(const FieldLine& l : lines)
  {
    const Eigen::Vector2f ab = l.to - l.from;
    const float lengthSquared = ab.squaredNorm();
    const float t = lengthSquared > 0.f ? std::clamp((point - l.from).dot(ab) / lengthSquared, 0.f, 1.f) : 0.f;
    const Eigen::Vector2f onLine = l.from + t * ab;
    if(const float distance = (onLine - point).norm(); distance < bestDistance)
      best = onLine, bestDistance = distance;
  }
  return best;
}

std::vector<FieldModel::Sample> FieldModel::sample(float spacing) const
{
  std::vector<Sample> samples;
  for(std::size_t i = 0; i < lines.size(); ++i)
  {
    const FieldLine& l = lines[i];
    const int steps = std::max(1, static_cast<int>(std::lround((l.to - l.from).norm() / spacing)));
    for(int k = 0; k <= steps; ++k)
      samples.push_back(
          {l.from + (l.to - l.from) * (static_cast<float>(k) / static_cast<float>(steps)), static_cast<int>(i)});
  }
  const int steps = std::max(8, static_cast<int>(std::lround(2.f * pi * circleRadius / spacing)));
  for(int k = 0; k < steps; ++k)
  {
    const float a = 2.f * pi * static_cast<float>(k) / static_cast<float>(steps);
    samples.push_back({{circleRadius * std::cos(a), circleRadius * std::sin(a)}, -1});
  }
  return samples;
}
} // namespace tessera
