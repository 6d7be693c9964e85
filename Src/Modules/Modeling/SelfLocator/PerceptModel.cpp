#include "Modules/Modeling/SelfLocator/PerceptModel.h"

#include "Framework/Validation.h"
#include "Libs/Math/Angle.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void PerceptModelParameters::validate() const
{
  checkRange("outlierProbability", outlierProbability, 0.0, 0.999);
  checkPositive("postBearingDeviation", postBearingDeviation);
  checkNonNegative("postDistanceDeviation", postDistanceDeviation);
  checkPositive("postMinDistanceDeviation", postMinDistanceDeviation);
  checkPositive("lineDeviation", lineDeviation);
  checkNonNegative("lineDeviationPerMetre", lineDeviationPerMetre);
  checkAtLeast("maxLinePoints", maxLinePoints, 1);
  checkPositive("effectiveLinePoints", effectiveLinePoints);
  checkPositive("circleDeviation", circleDeviation);
  checkNonNegative("goalWidthTolerance", goalWidthTolerance);
}

PerceptModel::PerceptModel(const FieldDimensions& dimensions, const PerceptModelParameters& parameters)
    : parameters(parameters), field_(dimensions), distanceMap(field_)
{
}

Observations PerceptModel::observe(const GoalPercept& goalPercept, const LinePercept& linePercept) const
{
  const PerceptModelParameters& p = parameters;
  Observations o;
  for(const GoalPost& post : goalPercept.posts)
  {
    const float bearingSigma = p.postBearingDeviation;
    const float distanceSigma = std::max(p.postMinDistanceDeviation, p.postDistanceDeviation * post.distance);
    o.posts.push_back({post.bearing, post.distance, 0.5f / (bearingSigma * bearingSigma),
                       0.5f / (distanceSigma * distanceSigma), post.side,
                       post.distance * Eigen::Vector2f(std::cos(post.bearing), std::sin(post.bearing)),
                       Eigen::Vector2f(std::cos(post.bearing), std::sin(post.bearing))});
  }
  // Two posts the goal's width apart are one goal; the left one (seen from the field) is at the
  // larger bearing.
  const float goalWidth = (field_.posts[0].position - field_.posts[1].position).norm();
  auto oneGoal = [&](const Observations::Post& a, const Observations::Post& b)
  {
    return std::abs((a.position - b.position).norm() - goalWidth) <= p.goalWidthTolerance &&
           (a.side == PostSide::unknown || b.side == PostSide::unknown || a.side != b.side);
  };
  for(std::size_t i = 0; i < o.posts.size() && !o.goal; ++i)
    for(std::size_t j = i + 1; j < o.posts.size() && !o.goal; ++j)
      if(oneGoal(o.posts[i], o.posts[j]))
      {
        const Observations::Post &a = o.posts[i], &b = o.posts[j];
        const bool aLeft = a.side == PostSide::left || b.side == PostSide::right ||
                           (a.side == PostSide::unknown && b.side == PostSide::unknown && a.bearing > b.bearing);
        const int ii = static_cast<int>(i), jj = static_cast<int>(j);
        o.goal = aLeft ? std::array<int, 2>{ii, jj} : std::array<int, 2>{jj, ii};
      }
  const std::vector<Eigen::Vector2f>& points = linePercept.points;
  const std::size_t usedPoints = std::min(points.size(), static_cast<std::size_t>(std::max(0, p.maxLinePoints)));
  for(std::size_t k = 0; k < usedPoints; ++k)
  {
    const Eigen::Vector2f& point = points[k * points.size() / usedPoints];
    const float sigma = p.lineDeviation + p.lineDeviationPerMetre * point.norm();
    o.points.push_back({point, 0.5f / (sigma * sigma)});
  }
  if(!o.points.empty())
    o.lineExponent = std::min(1.f, p.effectiveLinePoints / static_cast<float>(o.points.size()));
  if(linePercept.centreCircleSeen)
  {
    const float sigma = p.circleDeviation + p.lineDeviationPerMetre * linePercept.centreCircle.norm();
    o.circle = true;
    o.circleCentre = linePercept.centreCircle;
    o.circleWeight = 0.5f / (sigma * sigma);
  }
  return o;
}

double PerceptModel::logLikelihood(const Pose2f& pose, const Observations& o) const
{
  const double outlier = parameters.outlierProbability, inlier = 1.0 - outlier;
  const float c = std::cos(pose.rotation), s = std::sin(pose.rotation);
  const Eigen::Vector2f& t = pose.translation;
  double posts = 1.0;
  for(const Observations::Post& post : o.posts)
  {
    float best = 0.f;
    for(const FieldPost& known : field_.posts)
    {
      if(post.side != PostSide::unknown && post.side != known.side)
        continue;
      const float dx = known.position.x() - t.x(), dy = known.position.y() - t.y();
      const float rx = c * dx + s * dy, ry = -s * dx + c * dy;
      // The angle from the seen direction to the predicted one, without normalizing.
      const float bearingError = std::atan2(post.direction.x() * ry - post.direction.y() * rx,
                                            post.direction.x() * rx + post.direction.y() * ry);
      const float distanceError = std::sqrt(rx * rx + ry * ry) - post.distance;
      best = std::max(best, std::exp(-bearingError * bearingError * post.bearingWeight -
                                     distanceError * distanceError * post.distanceWeight));
    }
    posts *= outlier + inlier * best;
  }
  double lines = 1.0;
  for(const Observations::Point& point : o.points)
  {
    const Eigen::Vector2f onField(c * point.position.x() - s * point.position.y() + t.x(),
                                  s * point.position.x() + c * point.position.y() + t.y());
    const float d = distanceMap.distance(onField);
    lines *= outlier + inlier * std::exp(-d * d * point.weight);
  }
  double logLikelihood = std::log(posts) + o.lineExponent * std::log(lines);
  if(o.circle)
  {
    const Eigen::Vector2f predicted(-c * t.x() - s * t.y(), s * t.x() - c * t.y());
    logLikelihood +=
        std::log(outlier + inlier * std::exp(-(predicted - o.circleCentre).squaredNorm() * o.circleWeight));
  }
  return logLikelihood;
}

float PerceptModel::fit(const Pose2f& pose, const Observations& o) const
{
  float total = 0.f;
  int n = 0;
  const Pose2f toRobot = pose.inverse();
  for(const Observations::Post& post : o.posts)
  {
    float best = 0.f;
    for(const FieldPost& known : field_.posts)
    {
      if(post.side != PostSide::unknown && post.side != known.side)
        continue;
      const Eigen::Vector2f r = toRobot * known.position;
      const float bearingError = normalizeAngle(std::atan2(r.y(), r.x()) - post.bearing);
      const float distanceError = r.norm() - post.distance;
      best = std::max(best, std::exp(-bearingError * bearingError * post.bearingWeight -
                                     distanceError * distanceError * post.distanceWeight));
    }
    total += best;
    ++n;
  }
  for(const Observations::Point& point : o.points)
  {
    const float d = distanceMap.distance(pose * point.position);
    total += std::exp(-d * d * point.weight);
    ++n;
  }
  if(o.circle)
  {
    total += std::exp(-(toRobot * Eigen::Vector2f::Zero() - o.circleCentre).squaredNorm() * o.circleWeight);
    ++n;
  }
  return n > 0 ? total / static_cast<float>(n) : -1.f;
}
} // namespace tessera
