#include "Modules/Perception/LinePerceptor/LinePerceptor.h"

#include "Tools/Geometry/Projection.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace tessera
{
void LinePerceptorParameters::validate() const
{
  checkAtLeast("columnStep", columnStep, 1);
  checkAtLeast("rowStep", rowStep, 1);
  checkAtLeast("greenSearch", greenSearch, 0);
  checkNonNegative("maxWidthFactor", maxWidthFactor);
  checkNonNegative("pixelAllowance", pixelAllowance);
  checkNonNegative("maxDistance", maxDistance);
  checkNonNegative("obstacleMargin", obstacleMargin);
  checkAtLeast("iterations", iterations, 1);
  checkPositive("inlierDistance", inlierDistance);
  checkAtLeast("minSegmentPoints", minSegmentPoints, 2);
  checkNonNegative("minSegmentLength", minSegmentLength);
  checkNonNegative("maxPointGap", maxPointGap);
  checkAtLeast("maxSegments", maxSegments, 0);
  checkAtLeast("minCirclePoints", minCirclePoints, 3);
  checkNonNegative("minCircleBend", minCircleBend);
  checkNonNegative("circleRadiusTolerance", circleRadiusTolerance);
  checkRange("maxStraightShare", maxStraightShare, 0.f, 1.f);
}

namespace
{
struct LineFit
{
  Eigen::Vector2f centroid = Eigen::Vector2f::Zero();
  Eigen::Vector2f direction = Eigen::Vector2f::UnitX();
  float rms = 0.f; // of the distances to the line
};

/** The least-squares line through points (principal axis). */
LineFit fitLine(const std::vector<Eigen::Vector2f>& points)
{
  LineFit fit;
  for(const Eigen::Vector2f& p : points)
    fit.centroid += p;
  fit.centroid /= static_cast<float>(points.size());
  Eigen::Matrix2f scatter = Eigen::Matrix2f::Zero();
  for(const Eigen::Vector2f& p : points)
    scatter += (p - fit.centroid) * (p - fit.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> eigen(scatter);
  fit.direction = eigen.eigenvectors().col(1);
  fit.rms = std::sqrt(std::max(0.f, eigen.eigenvalues()(0)) / static_cast<float>(points.size()));
  return fit;
}

/** The radius of the least-squares circle (algebraic fit) through points; 0 if they are collinear. */
float fittedRadius(const std::vector<Eigen::Vector2f>& points)
{
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  for(const Eigen::Vector2f& p : points)
    mean += p;
  mean /= static_cast<float>(points.size());
  Eigen::Matrix3f ata = Eigen::Matrix3f::Zero();
  Eigen::Vector3f atb = Eigen::Vector3f::Zero();
  for(const Eigen::Vector2f& p : points)
  {
    const Eigen::Vector2f q = p - mean;
    const Eigen::Vector3f row(q.x(), q.y(), 1.f);
    ata += row * row.transpose();
    atb -= row * q.squaredNorm();
  }
  const Eigen::Vector3f def = ata.ldlt().solve(atb);
  const float squared = 0.25f * (def(0) * def(0) + def(1) * def(1)) - def(2);
  return std::isfinite(squared) && squared > 0.f ? std::sqrt(squared) : 0.f;
}

float distanceToLine(const Eigen::Vector2f& p, const Eigen::Vector2f& origin, const Eigen::Vector2f& direction)
{
  const Eigen::Vector2f d = p - origin;
  return std::abs(d.x() * direction.y() - d.y() * direction.x());
}
/** RANSAC: the points within `tolerance` of the best line through two of them are removed; returns how many. */
int removeBestLine(std::vector<Eigen::Vector2f>& points, float tolerance, int iterations, std::mt19937& random)
{
  if(points.size() < 2)
    return 0;
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  int best = 0;
  Eigen::Vector2f origin = Eigen::Vector2f::Zero(), direction = Eigen::Vector2f::UnitX();
  for(int it = 0; it < iterations; ++it)
  {
    const Eigen::Vector2f& a = points[pick(random)];
    const Eigen::Vector2f& b = points[pick(random)];
    if((a - b).norm() < 0.05f)
      continue;
    const Eigen::Vector2f d = (b - a).normalized();
    const int count = static_cast<int>(std::count_if(
        points.begin(), points.end(), [&](const Eigen::Vector2f& q) { return distanceToLine(q, a, d) <= tolerance; }));
    if(count > best)
      best = count, origin = a, direction = d;
  }
  if(best > 0)
    std::erase_if(points, [&](const Eigen::Vector2f& q) { return distanceToLine(q, origin, direction) <= tolerance; });
  return best;
}
} // namespace

ColourClass LinePerceptor::at(int x, int y) const
{
  const Image& img = *image;
  return colourTable->classify(img.y(x, y), img.u(x, y), img.v(x, y));
}

bool LinePerceptor::greenFollows(int x, int y, int dx, int dy) const
{
  for(int k = 1; k <= parameters->greenSearch; ++k)
  {
    const int xx = x + k * dx, yy = y + k * dy;
    if(xx < 0 || yy < 0 || xx >= image->width || yy >= image->height)
      return false;
    if(at(xx, yy) == ColourClass::green)
      return true;
  }
  return false;
}

void LinePerceptor::addRun(const Eigen::Vector2f& edgeA, const Eigen::Vector2f& edgeB, int pixels)
{
  const std::optional<Eigen::Vector2f> a = imageToGround(edgeA, *cameraMatrix, *cameraInfo);
  const std::optional<Eigen::Vector2f> b = imageToGround(edgeB, *cameraMatrix, *cameraInfo);
  if(!a || !b)
    return;
  const LinePerceptorParameters& p = *parameters;
  const float width = (*a - *b).norm();
  // A run crossing a line obliquely is wider than the line; one pixel more or less at the
  // edges is the image's resolution there.
  const float allowed =
      p.maxWidthFactor * fieldDimensions->lineWidth + p.pixelAllowance * width / static_cast<float>(pixels);
  const Eigen::Vector2f middle = 0.5f * (*a + *b);
  if(width <= allowed && middle.norm() <= p.maxDistance)
    linePercept->points.push_back(middle);
}

void LinePerceptor::scanColumns()
{
  const Image& img = *image;
  const int step = parameters->columnStep;
  for(int x = step / 2; x < img.width; x += step)
  {
    const float centre = static_cast<float>(x) + 0.5f;
    const int yTop = static_cast<int>(std::ceil(fieldBoundary->obstacleFreeYAt(centre)));
    for(int y = img.height - 1; y >= yTop; --y)
    {
      if(at(x, y) != ColourClass::white)
        continue;
      const int bottom = y;
      while(y - 1 >= yTop && at(x, y - 1) == ColourClass::white)
        --y;
      const int top = y;
      if(top - 1 >= yTop && greenFollows(x, bottom, 0, 1) && greenFollows(x, top, 0, -1) &&
         static_cast<float>(top) >=
             fieldBoundary->obstacleFreeYAt(centre, obstacleRadius[static_cast<std::size_t>(top)]))
        addRun({static_cast<float>(x) + 0.5f, static_cast<float>(bottom + 1)},
               {static_cast<float>(x) + 0.5f, static_cast<float>(top)}, bottom - top + 1);
    }
  }
}

void LinePerceptor::scanRows()
{
  const Image& img = *image;
  const FieldBoundary& boundary = *fieldBoundary;
  float highest = static_cast<float>(img.height);
  for(const Eigen::Vector2f& c : boundary.columns)
    highest = std::min(highest, c.y());
  const int step = parameters->rowStep;
  for(int y = img.height - 1 - step / 2; y >= static_cast<int>(std::ceil(highest)); y -= step)
    for(int x = 0; x < img.width; ++x)
    {
      if(at(x, y) != ColourClass::white)
        continue;
      const int left = x;
      while(x + 1 < img.width && at(x + 1, y) == ColourClass::white)
        ++x;
      const int right = x;
      const float row = static_cast<float>(y);
      const float radius = obstacleRadius[static_cast<std::size_t>(y)];
      if(row >= boundary.obstacleFreeYAt(static_cast<float>(left) + 0.5f, radius) &&
         row >= boundary.obstacleFreeYAt(static_cast<float>(right) + 0.5f, radius) && greenFollows(left, y, -1, 0) &&
         greenFollows(right, y, 1, 0))
        addRun({static_cast<float>(left), row + 0.5f}, {static_cast<float>(right + 1), row + 0.5f}, right - left + 1);
    }
}

void LinePerceptor::findCircle(std::vector<Eigen::Vector2f>& points, std::mt19937& random)
{
  const LinePerceptorParameters& p = *parameters;
  const float radius = fieldDimensions->centreCircleRadius;
  const int n = static_cast<int>(points.size());
  if(n < p.minCirclePoints || radius <= 0.f)
    return;
  auto inliersOf = [&](const Eigen::Vector2f& centre)
  {
    int count = 0;
    for(const Eigen::Vector2f& q : points)
      count += std::abs((q - centre).norm() - radius) <= p.inlierDistance;
    return count;
  };
  std::uniform_int_distribution<int> pick(0, n - 1);
  int best = 0;
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  for(int it = 0; it < p.iterations; ++it)
  {
    const Eigen::Vector2f& a = points[static_cast<std::size_t>(pick(random))];
    const Eigen::Vector2f& b = points[static_cast<std::size_t>(pick(random))];
    const float chord = (a - b).norm();
    if(chord < 0.1f || chord >= 2.f * radius)
      continue;
    // The two circles of this radius through a and b.
    const Eigen::Vector2f middle = 0.5f * (a + b);
    const Eigen::Vector2f normal = Eigen::Vector2f(b.y() - a.y(), a.x() - b.x()) / chord;
    const float offset = std::sqrt(radius * radius - 0.25f * chord * chord);
    for(const float s : {-1.f, 1.f})
    {
      const Eigen::Vector2f c = middle + s * offset * normal;
      const int count = inliersOf(c);
      if(count > best)
        best = count, centre = c;
    }
  }
  if(best < p.minCirclePoints)
    return;
  // Gauss-Newton on the centre: minimize the squared radial residuals of the inliers.
  std::vector<Eigen::Vector2f> inliers;
  for(int iteration = 0; iteration < 5; ++iteration)
  {
    inliers.clear();
    for(const Eigen::Vector2f& q : points)
      if(std::abs((q - centre).norm() - radius) <= p.inlierDistance)
        inliers.push_back(q);
    Eigen::Matrix2f jtj = Eigen::Matrix2f::Zero();
    Eigen::Vector2f jtr = Eigen::Vector2f::Zero();
    for(const Eigen::Vector2f& q : inliers)
    {
      const Eigen::Vector2f d = q - centre;
      const float length = std::max(d.norm(), 1e-6f);
      const Eigen::Vector2f jacobian = -d / length;
      jtj += jacobian * jacobian.transpose();
      jtr += jacobian * (length - radius);
    }
    if(std::abs(jtj.determinant()) < 1e-9f)
      break;
    centre -= jtj.inverse() * jtr;
  }
  inliers.clear();
  float squares = 0.f;
  for(const Eigen::Vector2f& q : points)
  {
    const float residual = (q - centre).norm() - radius;
    if(std::abs(residual) <= p.inlierDistance)
      inliers.push_back(q), squares += residual * residual;
  }
  if(static_cast<int>(inliers.size()) < p.minCirclePoints)
    return;
  // A straight line's points fit a large circle over a short stretch; the circle's bend
  // must show in its points.
  const float circleRms = std::sqrt(squares / static_cast<float>(inliers.size()));
  if(fitLine(inliers).rms < std::max(p.minCircleBend, 2.f * circleRms))
    return;
  // Points of a line and of a circle's arc together can lie near some circle of the
  // radius; only the circle's own points agree on it when the radius is left free.
  if(std::abs(fittedRadius(inliers) - radius) > p.circleRadiusTolerance * radius)
    return;
  // Nor must two straight pieces explain them, as at the corner of the penalty area: an
  // arc leaves a line within half the inlier distance only for a short chord.
  std::vector<Eigen::Vector2f> rest = inliers;
  const int straight = removeBestLine(rest, 0.5f * p.inlierDistance, p.iterations, random) +
                       removeBestLine(rest, 0.5f * p.inlierDistance, p.iterations, random);
  if(static_cast<float>(straight) > p.maxStraightShare * static_cast<float>(inliers.size()))
    return;
  linePercept->centreCircleSeen = true;
  linePercept->centreCircle = centre;
  std::erase_if(points,
                [&](const Eigen::Vector2f& q) { return std::abs((q - centre).norm() - radius) <= p.inlierDistance; });
}

void LinePerceptor::findSegments(std::vector<Eigen::Vector2f>& points, std::mt19937& random, float minLength,
                                 std::vector<Eigen::Vector2f>* left)
{
  const LinePerceptorParameters& p = *parameters;
  std::vector<Eigen::Vector2f> inliers;
  while(static_cast<int>(linePercept->segments.size()) < p.maxSegments &&
        static_cast<int>(points.size()) >= p.minSegmentPoints)
  {
    const int n = static_cast<int>(points.size());
    std::uniform_int_distribution<int> pick(0, n - 1);
    int best = 0;
    Eigen::Vector2f origin = Eigen::Vector2f::Zero(), direction = Eigen::Vector2f::UnitX();
    for(int it = 0; it < p.iterations; ++it)
    {
      const Eigen::Vector2f& a = points[static_cast<std::size_t>(pick(random))];
      const Eigen::Vector2f& b = points[static_cast<std::size_t>(pick(random))];
      if((a - b).norm() < 0.1f)
        continue;
      const Eigen::Vector2f d = (b - a).normalized();
      int count = 0;
      for(const Eigen::Vector2f& q : points)
        count += distanceToLine(q, a, d) <= p.inlierDistance;
      if(count > best)
        best = count, origin = a, direction = d;
    }
    if(best < p.minSegmentPoints)
      break;
    inliers.clear();
    for(const Eigen::Vector2f& q : points)
      if(distanceToLine(q, origin, direction) <= p.inlierDistance)
        inliers.push_back(q);
    const LineFit fit = fitLine(inliers);
    // The inliers along the fitted line, cut into pieces where they leave a gap.
    std::vector<std::pair<float, Eigen::Vector2f>> along;
    for(const Eigen::Vector2f& q : inliers)
      along.emplace_back((q - fit.centroid).dot(fit.direction), q);
    std::sort(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::size_t first = 0;
    for(std::size_t i = 1; i <= along.size(); ++i)
      if(i == along.size() || along[i].first - along[i - 1].first > p.maxPointGap)
      {
        const bool segment = static_cast<int>(i - first) >= p.minSegmentPoints &&
                             along[i - 1].first - along[first].first >= minLength &&
                             static_cast<int>(linePercept->segments.size()) < p.maxSegments;
        if(segment)
          linePercept->segments.push_back(
              {fit.centroid + along[first].first * fit.direction, fit.centroid + along[i - 1].first * fit.direction});
        else if(left)
          for(std::size_t k = first; k < i; ++k)
            left->push_back(along[k].second);
        first = i;
      }
    // This line's points are used up here; those of pieces too short are handed on in `left`.
    std::erase_if(points,
                  [&](const Eigen::Vector2f& q) { return distanceToLine(q, origin, direction) <= p.inlierDistance; });
  }
  if(left)
    left->insert(left->end(), points.begin(), points.end());
}

void LinePerceptor::update()
{
  LinePercept& out = *linePercept;
  out.points.clear();
  out.segments.clear();
  out.centreCircleSeen = false;
  out.centreCircle = Eigen::Vector2f::Zero();
  out.timestamp = image->timestamp;
  if(!cameraMatrix->isValid || !fieldBoundary->isValid || image->empty())
    return;
  // Per row, how many pixels the obstacle margin spans across the image's middle column.
  obstacleRadius.assign(static_cast<std::size_t>(image->height), 0.f);
  const float middle = 0.5f * static_cast<float>(image->width);
  for(int y = 0; y < image->height; ++y)
  {
    const float row = static_cast<float>(y) + 0.5f;
    const auto a = imageToGround({middle, row}, *cameraMatrix, *cameraInfo);
    const auto b = imageToGround({middle + 1.f, row}, *cameraMatrix, *cameraInfo);
    const float across = a && b ? (*a - *b).norm() : 0.f;
    obstacleRadius[static_cast<std::size_t>(y)] = across > 0.f ? parameters->obstacleMargin / across : 0.f;
  }
  scanColumns();
  scanRows();
  std::mt19937 random(parameters->seed); // reseeded each frame: the same image gives the same fit
  // A piece of the circle looks straight for as long as its sagitta stays within the
  // inlier distance: lines longer than that are lines for sure and go first, so that
  // their points cannot make a circle tangent to them; then the circle, then the rest.
  const float radius = fieldDimensions->centreCircleRadius, tolerance = parameters->inlierDistance;
  const float longestArcChord = 2.f * std::sqrt(std::max(0.f, 2.f * radius * tolerance));
  std::vector<Eigen::Vector2f> points = out.points, rest;
  findSegments(points, random, std::max(parameters->minSegmentLength, 1.5f * longestArcChord), &rest);
  findCircle(rest, random);
  findSegments(rest, random, parameters->minSegmentLength, nullptr);
}

MAKE_MODULE(LinePerceptor)
} // namespace tessera
