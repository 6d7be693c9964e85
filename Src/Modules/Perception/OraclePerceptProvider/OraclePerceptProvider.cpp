#include "Modules/Perception/OraclePerceptProvider/OraclePerceptProvider.h"

#include "Tools/Field/FieldModel.h"
#include "Tools/Geometry/Projection.h"

#include <algorithm>
#include <cmath>

namespace tessera
{
void OraclePerceptProviderParameters::validate() const
{
  // Deviations, distances, counts and rates are never negative (the seed may be anything),
  // rates are chances, and lines are sampled at a positive spacing.
  nlohmann::json magnitudes = *this;
  magnitudes.erase("seed");
  checkNumbersNonNegative(magnitudes);
  for(const auto& [key, rate] : {std::pair{"postMissRate", postMissRate}, std::pair{"falsePostRate", falsePostRate},
                                 std::pair{"lineMissRate", lineMissRate}, std::pair{"circleMissRate", circleMissRate},
                                 std::pair{"ballMissRate", ballMissRate}})
    checkRange(key, rate, 0.f, 1.f);
  checkPositive("linePointSpacing", linePointSpacing);
}

void OraclePerceptProvider::initialize()
{
  random.seed(static_cast<std::mt19937::result_type>(parameters->seed));
}

bool OraclePerceptProvider::missed(float rate)
{
  return std::uniform_real_distribution<float>(0.f, 1.f)(random) < rate;
}

float OraclePerceptProvider::gaussian(float sigma)
{
  return sigma > 0.f ? std::normal_distribution<float>(0.f, sigma)(random) : 0.f;
}

std::optional<Eigen::Vector2f> OraclePerceptProvider::inImage(const Eigen::Vector3f& pointInRobot) const
{
  const std::optional<Eigen::Vector2f> pixel = robotToImage(pointInRobot, *cameraMatrix, *cameraInfo);
  if(!pixel || pixel->x() < 0.f || pixel->y() < 0.f || pixel->x() >= static_cast<float>(cameraInfo->width) ||
     pixel->y() >= static_cast<float>(cameraInfo->height))
    return std::nullopt;
  return pixel;
}

void OraclePerceptProvider::update()
{
  if(!field || !sameGeometry(*fieldDimensions, fieldFor))
  {
    field = std::make_unique<FieldModel>(*fieldDimensions);
    fieldFor = *fieldDimensions;
    lineSamples = field->sample(parameters->linePointSpacing);
  }

  const double time = frameInfo->time;
  *goalPercept = GoalPercept{};
  *linePercept = LinePercept{};
  *ballPercept = BallPercept{};
  goalPercept->timestamp = linePercept->timestamp = ballPercept->timestamp = time;
  // A fallen robot or an unknown camera pose sees nothing a perceptor could place.
  if(!cameraMatrix->isValid || !groundTruthRobotPose->upright)
    return;

  const Pose2f& pose = groundTruthRobotPose->pose;
  perceivePosts(pose);
  perceiveLines(pose);
  perceiveBall();
}

void OraclePerceptProvider::perceivePosts(const Pose2f& pose)
{
  const OraclePerceptProviderParameters& p = *parameters;
  const FieldDimensions& f = *fieldDimensions;
  auto report = [&](const Eigen::Vector2f& truePosition, const Eigen::Vector2f& pixel, PostSide side)
  {
    const float distance = truePosition.norm() * (1.f + gaussian(p.postDistanceDeviation));
    const float bearing =
        normalizeAngle(std::atan2(truePosition.y(), truePosition.x()) + gaussian(p.postBearingDeviation));
    GoalPost post;
    post.distance = std::max(0.f, distance);
    post.bearing = bearing;
    post.position = post.distance * Eigen::Vector2f(std::cos(bearing), std::sin(bearing));
    post.positionInImage = pixel;
    post.side = side;
    goalPercept->posts.push_back(post);
  };

  for(const FieldPost& fieldPost : field->posts)
  {
    const Eigen::Vector2f relative = pose.inverse() * fieldPost.position;
    if(relative.norm() > p.maxPostDistance)
      continue;
    const std::optional<Eigen::Vector2f> foot = inImage({relative.x(), relative.y(), 0.f});
    if(!foot || missed(p.postMissRate))
      continue;
    PostSide side = PostSide::unknown;
    if(p.sideFromCrossbar)
    {
      // A quarter of the goal's width along the crossbar, towards the other post.
      const Eigen::Vector2f inwards(0.f, fieldPost.position.y() > 0.f ? -1.f : 1.f);
      const Eigen::Vector2f bar =
          pose.inverse() * Eigen::Vector2f(fieldPost.position + 0.25f * f.goalInnerWidth * inwards);
      if(inImage({bar.x(), bar.y(), f.goalHeight + f.goalPostRadius}))
        side = fieldPost.side;
    }
    report(relative, *foot, side);
  }

  if(p.falsePostRate > 0.f && missed(p.falsePostRate))
  {
    // Something post-like standing on the ground somewhere in the image's lower half.
    const float u = std::uniform_real_distribution<float>(0.f, static_cast<float>(cameraInfo->width))(random);
    const float v = std::uniform_real_distribution<float>(0.5f, 1.f)(random) * static_cast<float>(cameraInfo->height);
    const std::optional<Eigen::Vector2f> ground = imageToGround({u, v}, *cameraMatrix, *cameraInfo);
    if(ground && ground->norm() <= p.maxPostDistance)
      report(*ground, {u, v}, PostSide::unknown);
  }
}

void OraclePerceptProvider::perceiveLines(const Pose2f& pose)
{
  const OraclePerceptProviderParameters& p = *parameters;
  const Pose2f toRobot = pose.inverse();
  int circlePointsInView = 0;
  int runLine = -2; // the line of the current run of consecutive points in view
  Eigen::Vector2f runFrom = Eigen::Vector2f::Zero(), runTo = Eigen::Vector2f::Zero();
  int runLength = 0;
  auto closeRun = [&]()
  {
    if(runLine >= 0 && runLength >= 2)
      linePercept->segments.push_back({runFrom, runTo});
    runLine = -2;
    runLength = 0;
  };

  std::vector<Eigen::Vector2f> points;
  for(const FieldModel::Sample& sample : lineSamples)
  {
    const Eigen::Vector2f relative = toRobot * sample.point;
    const float distance = relative.norm();
    const bool visible = distance <= p.maxLineDistance && inImage({relative.x(), relative.y(), 0.f});
    if(!visible || sample.line != runLine)
      closeRun();
    if(!visible)
      continue;
    if(sample.line < 0)
      ++circlePointsInView;
    if(missed(p.lineMissRate))
      continue;
    const float sigma = p.lineDeviation + p.lineDeviationPerMetre * distance;
    const Eigen::Vector2f seen = relative + Eigen::Vector2f(gaussian(sigma), gaussian(sigma));
    points.push_back(seen);
    if(sample.line >= 0)
    {
      if(runLength == 0)
      {
        runLine = sample.line;
        runFrom = seen;
      }
      runTo = seen;
      ++runLength;
    }
  }
  closeRun();

  // A perceptor reports a bounded number of points; which ones is up to chance.
  const std::size_t keep = static_cast<std::size_t>(p.maxLinePoints);
  if(points.size() > keep)
  {
    for(std::size_t i = 0; i < keep; ++i)
      std::swap(points[i], points[std::uniform_int_distribution<std::size_t>(i, points.size() - 1)(random)]);
    points.resize(keep);
  }
  linePercept->points = std::move(points);

  if(circlePointsInView >= p.minCirclePoints && !missed(p.circleMissRate))
  {
    const Eigen::Vector2f centre = toRobot * Eigen::Vector2f::Zero();
    const float sigma = p.circleDeviation + p.lineDeviationPerMetre * centre.norm();
    linePercept->centreCircleSeen = true;
    linePercept->centreCircle = centre + Eigen::Vector2f(gaussian(sigma), gaussian(sigma));
  }
}

void OraclePerceptProvider::perceiveBall()
{
  const OraclePerceptProviderParameters& p = *parameters;
  const Eigen::Vector2f& relative = groundTruthBall->relative;
  const float distance = relative.norm();
  const float radius = fieldDimensions->ballRadius;
  const Eigen::Vector3f centre(relative.x(), relative.y(), radius);
  const std::optional<Eigen::Vector2f> pixel = inImage(centre);
  if(distance > p.maxBallDistance || !pixel || missed(p.ballMissRate))
    return;
  const float sigma = p.ballDeviation + p.ballDeviationPerMetre * distance;
  ballPercept->seen = true;
  ballPercept->position = relative + Eigen::Vector2f(gaussian(sigma), gaussian(sigma));
  ballPercept->positionInImage = *pixel;
  const Eigen::Vector3f inCamera = cameraMatrix->pose.inverse() * centre;
  ballPercept->radiusInImage = cameraInfo->focalLength() * radius / inCamera.norm(); // small-angle
}

MAKE_MODULE(OraclePerceptProvider)
} // namespace tessera
