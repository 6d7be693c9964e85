#include "Modules/Perception/BallPerceptor/BallPerceptor.h"

#include "Libs/Math/Angle.h"
#include "Tools/Geometry/Projection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera
{
void BallPerceptorParameters::validate() const
{
  checkAtLeast("minStep", minStep, 1);
  checkNotBelow("maxStep", maxStep, "minStep", minStep);
  checkNonNegative("minRadiusRatio", minRadiusRatio);
  checkNotBelow("maxRadiusRatio", maxRadiusRatio, "minRadiusRatio", minRadiusRatio);
  checkRange("minEdgePoints", minEdgePoints, 0, 16);
  checkAtLeast("maxGap", maxGap, 0);
}

bool BallPerceptor::isBall(int x, int y) const
{
  const Image& img = *image;
  return x >= 0 && y >= 0 && x < img.width && y < img.height &&
         colourTable->classify(img.y(x, y), img.u(x, y), img.v(x, y)) == ColourClass::orange;
}

int BallPerceptor::extent(float x, float y, float dx, float dy) const
{
  int steps = 0, gap = 0;
  for(int k = 1;; ++k)
  {
    const int xx = static_cast<int>(std::floor(x + static_cast<float>(k) * dx));
    const int yy = static_cast<int>(std::floor(y + static_cast<float>(k) * dy));
    if(xx < 0 || yy < 0 || xx >= image->width || yy >= image->height)
      return steps;
    if(isBall(xx, yy))
      steps = k, gap = 0;
    else if(++gap > parameters->maxGap)
      return steps;
  }
}

float BallPerceptor::expectedRadius(const Eigen::Vector2f& pixel) const
{
  const float r = fieldDimensions->ballRadius;
  const std::optional<Eigen::Vector3f> centre = rayToPlane(imageToRay(pixel, *cameraMatrix, *cameraInfo), r);
  if(!centre)
    return 0.f;
  const Eigen::Vector3f inCamera = cameraMatrix->pose.inverse() * *centre;
  const float d = inCamera.norm();
  if(inCamera.x() <= minProjectionDepth || d <= r)
    return 0.f;
  // A sphere's outline seen from d away subtends asin(r / d) around its centre's ray.
  return cameraInfo->focalLength() * r / std::sqrt(d * d - r * r);
}

std::optional<BallPerceptor::Candidate> BallPerceptor::examine(int x, int y, Box& blob) const
{
  const BallPerceptorParameters& p = *parameters;
  const float fx = static_cast<float>(x) + 0.5f, fy = static_cast<float>(y) + 0.5f;
  // A first centre from the blob's extent through the seed, then its edge all round.
  const float left = fx - static_cast<float>(extent(fx, fy, -1.f, 0.f));
  const float right = fx + static_cast<float>(extent(fx, fy, 1.f, 0.f));
  const float middleX = std::floor(0.5f * (left + right)) + 0.5f;
  const float top = fy - static_cast<float>(extent(middleX, fy, 0.f, -1.f));
  const float bottom = fy + static_cast<float>(extent(middleX, fy, 0.f, 1.f));
  const Eigen::Vector2f start(middleX, std::floor(0.5f * (top + bottom)) + 0.5f);
  blob = {left - 1.f, top - 1.f, right + 1.f, bottom + 1.f};

  std::vector<Eigen::Vector2f> edge;
  for(int k = 0; k < 16; ++k)
  {
    const float angle = static_cast<float>(k) * pi / 8.f;
    const float dx = std::cos(angle), dy = std::sin(angle);
    const int steps = extent(start.x(), start.y(), dx, dy);
    // An edge at the image's border is the border, not the ball's.
    const float ex = start.x() + static_cast<float>(steps + 1) * dx,
                ey = start.y() + static_cast<float>(steps + 1) * dy;
    if(ex < 0.f || ey < 0.f || ex >= static_cast<float>(image->width) || ey >= static_cast<float>(image->height))
      continue;
    edge.push_back(start + (static_cast<float>(steps) + 0.5f) * Eigen::Vector2f(dx, dy));
    blob = {std::min(blob.x0, edge.back().x() - 1.f), std::min(blob.y0, edge.back().y() - 1.f),
            std::max(blob.x1, edge.back().x() + 1.f), std::max(blob.y1, edge.back().y() + 1.f)};
  }
  if(static_cast<int>(edge.size()) < p.minEdgePoints)
    return std::nullopt;

  // Algebraic circle fit (Kasa): x^2 + y^2 + D x + E y + F = 0 in the least-squares sense,
  // relative to the start point for conditioning.
  Eigen::MatrixXf a(edge.size(), 3);
  Eigen::VectorXf b(edge.size());
  for(std::size_t i = 0; i < edge.size(); ++i)
  {
    const Eigen::Vector2f q = edge[i] - start;
    a.row(static_cast<Eigen::Index>(i)) << q.x(), q.y(), 1.f;
    b(static_cast<Eigen::Index>(i)) = -(q.x() * q.x() + q.y() * q.y());
  }
  const Eigen::Vector3f def = a.colPivHouseholderQr().solve(b);
  Candidate c;
  c.centre = start + Eigen::Vector2f(-0.5f * def(0), -0.5f * def(1));
  const float squared = 0.25f * (def(0) * def(0) + def(1) * def(1)) - def(2);
  if(!(squared > 0.f))
    return std::nullopt;
  c.radius = std::sqrt(squared);

  // A ball on the carpet has its centre below the carpet's far edge (unless it is more
  // than about ten metres away); orange things of the backdrop do not.
  if(c.centre.y() < fieldBoundary->yAt(c.centre.x()))
    return std::nullopt;
  const float expected = expectedRadius(c.centre);
  if(expected <= 0.f)
    return std::nullopt;
  const float ratio = c.radius / expected;
  if(ratio < p.minRadiusRatio || ratio > p.maxRadiusRatio)
    return std::nullopt;
  const std::optional<Eigen::Vector3f> centre =
      rayToPlane(imageToRay(c.centre, *cameraMatrix, *cameraInfo), fieldDimensions->ballRadius);
  if(!centre)
    return std::nullopt;
  c.position = centre->head<2>();
  c.score = std::abs(std::log(ratio));
  return c;
}

void BallPerceptor::update()
{
  BallPercept& out = *ballPercept;
  out = BallPercept{};
  out.timestamp = image->timestamp;
  const FieldBoundary& boundary = *fieldBoundary;
  if(!cameraMatrix->isValid || !boundary.isValid || image->empty() || fieldDimensions->ballColour != BallColour::orange)
    return;

  const BallPerceptorParameters& p = *parameters;
  const Image& img = *image;
  float highest = static_cast<float>(img.height);
  for(const Eigen::Vector2f& h : boundary.hull)
    highest = std::min(highest, h.y());

  std::vector<Box> examined; // blobs looked at already, found or not: their pixels need no second look
  std::optional<Candidate> best;
  const float middle = 0.5f * static_cast<float>(img.width);
  for(int y = img.height - 1; y >= 0;)
  {
    const float radius = expectedRadius({middle, static_cast<float>(y) + 0.5f});
    const int step = std::clamp(static_cast<int>(radius), p.minStep, p.maxStep);
    // A ball's top may rise above the boundary by its diameter, not more.
    if(static_cast<float>(y) < highest - 2.f * radius)
      break;
    for(int x = step / 2; x < img.width; x += step)
    {
      const float fx = static_cast<float>(x) + 0.5f, fy = static_cast<float>(y) + 0.5f;
      if(fy < boundary.yAt(fx) - 2.f * radius || !isBall(x, y))
        continue;
      if(std::any_of(examined.begin(), examined.end(), [&](const Box& b) { return b.contains(fx, fy); }))
        continue;
      Box blob{};
      const std::optional<Candidate> c = examine(x, y, blob);
      examined.push_back(blob);
      if(c && (!best || c->score < best->score))
        best = c;
    }
    y -= step;
  }
  if(best)
  {
    out.seen = true;
    out.position = best->position;
    out.positionInImage = best->centre;
    out.radiusInImage = best->radius;
  }
}

MAKE_MODULE(BallPerceptor)
} // namespace tessera
