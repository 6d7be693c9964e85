#include "Evaluation/MatchMcap.h"

#include "Libs/Colour/FullRangeYuv.h"
#include "Libs/Mcap/Foxglove.h"
#include "Platform/Log/McapExport.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

namespace tessera
{
namespace
{
using json = nlohmann::json;
using foxglove::Colour;

const Colour white{1.f, 1.f, 1.f, 1.f};
const Colour flippedColour{1.f, 0.f, 1.f, 0.8f};

Colour teamColour(int team, float alpha)
{
  return team == 1 ? Colour{0.2f, 0.45f, 1.f, alpha} : Colour{1.f, 0.35f, 0.2f, alpha};
}

std::string robotName(const MatchRobot& robot)
{
  return "team" + std::to_string(robot.team) + "-" + std::to_string(robot.number);
}

/** The frame id of a team's field frame: what its robots log is in it. */
std::string teamFrame(int team)
{
  return "team" + std::to_string(team) + "/field";
}

/** Team 2 sees the field turned by pi (Referee::toTeam). */
Pose2f toGlobal(int team, const Pose2f& pose)
{
  return team == 2 ? pose.mirrored() : pose;
}
Eigen::Vector2f toGlobal(int team, const Eigen::Vector2f& point)
{
  return team == 2 ? Eigen::Vector2f(-point) : point;
}

/** The segments of the field's lines (a LINE_LIST) and of its goals, at ground level. */
json fieldEntity(const FieldDimensions& f)
{
  std::vector<Eigen::Vector3f> lines;
  const auto segment = [&](float x0, float y0, float x1, float y1)
  {
    lines.emplace_back(x0, y0, 0.f);
    lines.emplace_back(x1, y1, 0.f);
  };
  const auto rectangle = [&](float x0, float y0, float x1, float y1)
  {
    segment(x0, y0, x1, y0);
    segment(x1, y0, x1, y1);
    segment(x1, y1, x0, y1);
    segment(x0, y1, x0, y0);
  };
  const float l = f.halfLength() - 0.5f * f.lineWidth, w = f.halfWidth() - 0.5f * f.lineWidth; // line centres
  rectangle(-l, -w, l, w);
  segment(0.f, -w, 0.f, w);
  constexpr int circleSegments = 48;
  for(int i = 0; i < circleSegments; ++i)
  {
    const float a0 = 2.f * pi * static_cast<float>(i) / circleSegments;
    const float a1 = 2.f * pi * static_cast<float>(i + 1) / circleSegments;
    const float r = f.centreCircleRadius;
    segment(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1));
  }
  for(const float side : {-1.f, 1.f})
  {
    rectangle(side * l, -0.5f * f.penaltyAreaWidth, side * (l - f.penaltyAreaLength), 0.5f * f.penaltyAreaWidth);
    if(f.goalAreaLength > 0.f)
      rectangle(side * l, -0.5f * f.goalAreaWidth, side * (l - f.goalAreaLength), 0.5f * f.goalAreaWidth);
    const float mark = side * (f.halfLength() - f.penaltyMarkDistance), arm = 0.05f;
    segment(mark - arm, 0.f, mark + arm, 0.f);
    segment(mark, -arm, mark, arm);
  }
  json entity = foxglove::sceneEntity(0, "field", "field");
  entity["lines"].push_back(foxglove::lineList(lines, f.lineWidth, white));

  // Goals: posts, crossbar and the back of the net's frame.
  std::vector<Eigen::Vector3f> goals;
  const Colour goalColour = f.goalColour == GoalColour::yellow ? Colour{1.f, 0.85f, 0.f, 1.f} : white;
  for(const float side : {-1.f, 1.f})
  {
    const float x = side * f.halfLength(), back = side * (f.halfLength() + f.goalDepth), y = f.goalPostY();
    const float h = f.goalHeight;
    for(const float post : {-y, y})
    {
      goals.insert(goals.end(), {{x, post, 0.f}, {x, post, h}, {x, post, h}, {back, post, h}});
      goals.insert(goals.end(), {{back, post, h}, {back, post, 0.f}, {back, post, 0.f}, {x, post, 0.f}});
    }
    goals.insert(goals.end(), {{x, -y, h}, {x, y, h}, {back, -y, h}, {back, y, h}, {back, -y, 0.f}, {back, y, 0.f}});
  }
  entity["lines"].push_back(foxglove::lineList(goals, 2.f * f.goalPostRadius, goalColour));
  return entity;
}

std::string describe(const RefereeEvent& e)
{
  std::string text = json(e.type).get<std::string>();
  if(e.team > 0)
    text += " team " + std::to_string(e.team) + " #" + std::to_string(e.number);
  text += ": " + detailText(e);
  if((e.type == RefereeEventType::penalty || e.type == RefereeEventType::fall) && e.end >= 0.0)
    text += " (until " + std::to_string(e.end) + " s)";
  return text;
}

/** Logged camera images as JPEG (quality 90): raw, a match's images would be gigabytes; the logs keep them lossless. */
json jpegImage(std::uint64_t ns, const Image& image)
{
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  yuyvToBgr(image.yuyv.data(), image.width, image.height, bgr.data);
  std::vector<std::uint8_t> jpeg;
  if(!cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90}))
    throw std::runtime_error("cannot encode a camera image as JPEG");
  return foxglove::compressedImage(ns, json(image.camera).get<std::string>(), "jpeg", jpeg);
}

json stateOf(const RobotFrame& f, const StatisticsParameters& parameters)
{
  using foxglove::rounded;
  const bool flipped = f.estimateValid && isFlipped(f.estimate, f.truth, parameters.metresPerRadian);
  return {{"time", rounded(f.time)},
          {"phase", f.phase},
          {"penalized", f.penalized},
          {"upright", f.upright},
          {"estimateValid", f.estimateValid},
          {"flipped", flipped},
          {"positionError", rounded((f.estimate.translation - f.truth.translation).norm())},
          {"orientationError", rounded(std::abs(normalizeAngle(f.estimate.rotation - f.truth.rotation)))},
          {"sideConfidence", rounded(f.sideConfidence)},
          {"compassValid", f.compassValid},
          {"compassTiles", f.compassTiles},
          {"compassPeak", rounded(f.compassPeak)},
          {"compassTrueMass", rounded(f.compassTrueMass)}};
}
} // namespace

void writeMatchMcap(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& file,
                    const std::filesystem::path& logDirectory)
{
  McapWriter writer(file);
  foxglove::JsonMcap out(writer);
  const FieldDimensions& field = match.scene.field;
  const json fieldScene = foxglove::sceneUpdate(json::array({fieldEntity(field)}));
  const json generic = {{"type", "object"}};

  std::size_t frames = 0;
  for(const MatchRobot& robot : match.robots)
    frames = std::max(frames, robot.track.frames.size());
  double nextField = 0.0;
  for(std::size_t k = 0; k < frames; ++k)
  {
    json entities = json::array();
    std::uint64_t ns = 0;
    for(const MatchRobot& robot : match.robots)
    {
      if(k >= robot.track.frames.size())
        continue;
      const RobotFrame& f = robot.track.frames[k];
      ns = foxglove::nanoseconds(f.time);
      const std::string name = robotName(robot);
      const Pose2f truth = toGlobal(robot.team, f.truth), estimate = toGlobal(robot.team, f.estimate);
      out.write("/" + name + "/truth", "foxglove.PoseInFrame", ns, foxglove::poseInFrame(ns, "field", truth));
      const json state = stateOf(f, parameters);
      out.write("/" + name + "/state", "tessera.RobotState", generic, ns, state);
      json entity = foxglove::sceneEntity(ns, "field", name);
      entity["arrows"].push_back(foxglove::arrow(truth, 0.05f, 0.4f, teamColour(robot.team, 1.f)));
      entity["texts"].push_back(foxglove::text({truth.translation.x(), truth.translation.y(), 0.5f},
                                               std::to_string(robot.team) + "-" + std::to_string(robot.number), 0.2f,
                                               white));
      if(f.estimateValid)
      {
        out.write("/" + name + "/estimate", "foxglove.PoseInFrame", ns, foxglove::poseInFrame(ns, "field", estimate));
        entity["arrows"].push_back(foxglove::arrow(
            estimate, 0.1f, 0.4f, state["flipped"].get<bool>() ? flippedColour : teamColour(robot.team, 0.4f)));
      }
      entities.push_back(entity);
    }
    const MatchRobot& first = match.robots.front();
    if(k < first.track.frames.size())
    {
      const Eigen::Vector2f ball = toGlobal(first.team, first.track.frames[k].ball);
      out.write("/ball", "foxglove.PoseInFrame", ns,
                foxglove::poseInFrame(ns, "field", Pose2f(0.f, ball), field.ballRadius));
      json entity = foxglove::sceneEntity(ns, "field", "ball");
      entity["spheres"].push_back(foxglove::sphere({ball.x(), ball.y(), field.ballRadius}, 2.f * field.ballRadius,
                                                   Colour{1.f, 0.5f, 0.f, 1.f}));
      entities.push_back(entity);
    }
    out.write("/scene", "foxglove.SceneUpdate", ns, foxglove::sceneUpdate(entities));
    if(static_cast<double>(ns) * 1e-9 >= nextField)
    {
      out.write("/field", "foxglove.SceneUpdate", ns, fieldScene);
      for(int team = 1; team <= 2; ++team)
        out.write("/tf", "foxglove.FrameTransform", ns,
                  foxglove::frameTransform(ns, "field", teamFrame(team), toGlobal(team, Pose2f())));
      nextField += 1.0;
    }
  }
  for(const RefereeEvent& e : match.events)
  {
    const std::uint64_t ns = foxglove::nanoseconds(e.time);
    const int level =
        e.type == RefereeEventType::goal || e.type == RefereeEventType::penalty || e.type == RefereeEventType::fall ? 3
                                                                                                                    : 2;
    out.write("/referee", "foxglove.Log", ns, foxglove::log(ns, level, describe(e), "referee"));
    out.write("/referee/events", "tessera.RefereeEvent", generic, ns, json(e));
  }
  if(!logDirectory.empty() && std::filesystem::is_directory(logDirectory))
  {
    std::vector<std::filesystem::path> logs;
    for(const auto& entry : std::filesystem::directory_iterator(logDirectory))
      if(entry.path().extension() == ".log")
        logs.push_back(entry.path());
    std::sort(logs.begin(), logs.end());
    for(const std::filesystem::path& log : logs)
    {
      const LogReader reader(log);
      const int team = reader.header().recordedWith.value("player", json::array({1, 0}))[0].get<int>();
      exportLog(reader, out, {"/" + log.stem().string(), teamFrame(team)}, jpegImage);
    }
  }
  writer.close();
}
} // namespace tessera
