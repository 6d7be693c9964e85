// perceptiondebug: what the perception makes of one simulated camera image. Renders a
// scene as a robot there sees it, runs the perception modules on it and writes a PNG with
// the camera image (field boundary: columns' ends as dots and the hull; goal posts' foot
// points and extents; line points and segments; the ball's circle) beside the image as
// the ColourTable classifies it. Prints the percepts and, for comparison, the true posts
// and ball relative to the robot.
#include "Evaluation/DebugDrawing.h"
#include "Evaluation/PerceptionRig.h"
#include "Framework/App.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/GroundTruthBall.h"
#include "Representations/Infrastructure/GroundTruthRobotPose.h"
#include "Representations/Infrastructure/Image.h"
#include "Representations/Perception/BallPercept.h"
#include "Representations/Perception/CameraMatrix.h"
#include "Representations/Perception/ColourTable.h"
#include "Representations/Perception/FieldBoundary.h"
#include "Representations/Perception/GoalPercept.h"
#include "Representations/Perception/LinePercept.h"
#include "Simulator/RobotPlacement.h"
#include "Simulator/Scene.h"
#include "Tools/Geometry/Projection.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

using namespace tessera;

namespace
{
const char* usage =
    "usage: perceptiondebug SCENE.json [--player TEAM:NUMBER] [--pose X Y ROTATION] [--head YAW PITCH]\n"
    "                       [--camera upper|lower] [--out FILE.png] [--config DIR --location L ...]\n"
    "The pose is in the scene's global frame (team 1 plays towards +x); the location defaults to the scene's.\n";

cv::Point pt(const Eigen::Vector2f& p)
{
  return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

cv::Vec3b paint(ColourClass c)
{
  switch(c)
  {
  case ColourClass::green:
    return {40, 140, 40};
  case ColourClass::white:
    return {255, 255, 255};
  case ColourClass::black:
    return {0, 0, 0};
  case ColourClass::yellow:
    return {0, 220, 240};
  case ColourClass::orange:
    return {0, 128, 255};
  default:
    return {128, 128, 128};
  }
}

int debugPerception(CommandLine& line)
{
  const ConfigOptions options = ConfigOptions::take(line.arguments());
  const RobotPlacement placement = RobotPlacement::take(line);
  const CameraId camera =
      line.choice("--camera", {"upper", "lower"}, "upper") == "upper" ? CameraId::upper : CameraId::lower;
  const std::string out = line.value("--out", "perceptiondebug.png");
  const std::string scenePath = line.positional(1, 1).front();

  const Scene scene = loadScene(scenePath, {}, options.root);
  PerceptionRig rig(scene, Config::fromOptions(options, scene.location), placement.team, placement.number);
  placement.apply(rig.world);
  rig.look(camera);

  const Blackboard& b = rig.cycle.blackboard();
  const Image& image = b.get<Image>();
  const ColourTable& table = b.get<ColourTable>();
  cv::Mat view(image.height, 2 * image.width, CV_8UC3);
  cv::Mat left = view(cv::Rect(0, 0, image.width, image.height));
  imageToBgr(image).copyTo(left);
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x)
      view.at<cv::Vec3b>(y, x + image.width) = paint(table.classify(image.y(x, y), image.u(x, y), image.v(x, y)));

  const FieldBoundary& boundary = b.get<FieldBoundary>();
  for(const Eigen::Vector2f& c : boundary.columns)
    cv::circle(left, pt(c), 1, {255, 0, 255}, cv::FILLED);
  for(std::size_t i = 1; i < boundary.hull.size(); ++i)
    cv::line(left, pt(boundary.hull[i - 1]), pt(boundary.hull[i]), {255, 255, 0}, 1);

  const CameraMatrix& cm = b.get<CameraMatrix>();
  const CameraInfo& info = b.get<CameraInfo>();
  const LinePercept& lines = b.get<LinePercept>();
  for(const Eigen::Vector2f& p : lines.points)
    if(const auto px = robotToImage({p.x(), p.y(), 0.f}, cm, info))
      cv::circle(left, pt(*px), 2, {0, 0, 255}, cv::FILLED);
  for(const LineSegment& s : lines.segments)
  {
    const auto a = robotToImage({s.from.x(), s.from.y(), 0.f}, cm, info);
    const auto c = robotToImage({s.to.x(), s.to.y(), 0.f}, cm, info);
    if(a && c)
      cv::line(left, pt(*a), pt(*c), {255, 0, 0}, 2);
  }
  if(lines.centreCircleSeen)
    std::cout << "centre circle at " << lines.centreCircle.transpose() << "\n";

  const GoalPercept& goals = b.get<GoalPercept>();
  for(const GoalPost& p : goals.posts)
  {
    cv::drawMarker(left, pt(p.positionInImage), {0, 0, 255}, cv::MARKER_CROSS, 12, 2);
    std::printf("post: distance %.3f bearing %.2f deg side %s at (%.3f, %.3f), image (%.1f, %.1f)\n", p.distance,
                radToDeg(p.bearing), nlohmann::json(p.side).get<std::string>().c_str(), p.position.x(), p.position.y(),
                p.positionInImage.x(), p.positionInImage.y());
  }
  const BallPercept& ball = b.get<BallPercept>();
  if(ball.seen)
  {
    cv::circle(left, pt(ball.positionInImage), std::max(1, static_cast<int>(ball.radiusInImage)), {255, 0, 0}, 1);
    std::printf("ball: (%.3f, %.3f) distance %.3f, image (%.1f, %.1f) r %.1f\n", ball.position.x(), ball.position.y(),
                ball.position.norm(), ball.positionInImage.x(), ball.positionInImage.y(), ball.radiusInImage);
  }

  const FieldDimensions& f = b.get<FieldDimensions>();
  const Pose2f truth = b.get<GroundTruthRobotPose>().pose;
  for(const float side : {-1.f, 1.f})
    for(const float s : {-1.f, 1.f})
    {
      const Eigen::Vector3f post = fieldToRobot({side * goalPostX(f), s * f.goalPostY(), 0.f}, truth);
      std::printf("true post (%.1f, %.1f): distance %.3f bearing %.2f deg\n", side * goalPostX(f), s * f.goalPostY(),
                  post.head<2>().norm(), radToDeg(std::atan2(post.y(), post.x())));
    }
  const Eigen::Vector2f trueBall = b.get<GroundTruthBall>().relative;
  std::printf("true ball: (%.3f, %.3f) distance %.3f\n", trueBall.x(), trueBall.y(), trueBall.norm());
  std::printf("%zu line points, %zu segments\n", lines.points.size(), lines.segments.size());
  if(!cv::imwrite(out, view))
    throw std::runtime_error(out + ": cannot be written");
  return exitSuccess;
}
} // namespace

int main(int argc, char** argv)
{
  return runApp(argc, argv, usage, debugPerception);
}
