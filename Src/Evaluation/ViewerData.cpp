#include "Evaluation/ViewerData.h"

#include "Evaluation/DebugDrawing.h"
#include "Evaluation/ReportText.h"
#include "Libs/Math/Angle.h"
#include "Libs/Text/Base64.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace tessera
{
namespace
{
int milli(double value)
{
  return static_cast<int>(std::lround(1000.0 * value));
}
int percent(double share)
{
  return static_cast<int>(std::lround(100.0 * share));
}

nlohmann::json histogramJson(const ColourHistogram& histogram)
{
  nlohmann::json bins = nlohmann::json::array();
  for(float share : histogram.bins)
    bins.push_back(percent(share));
  return bins;
}

/** The bins that round to more than 0 % of the peak, as [bin, per cent]: a density has few. */
nlohmann::json pdfJson(const OrientationPDF& pdf)
{
  nlohmann::json density = nlohmann::json::array();
  const float peak = *std::max_element(pdf.density.begin(), pdf.density.end());
  for(std::size_t bin = 0; pdf.isValid && peak > 0.f && bin < pdf.density.size(); ++bin)
    if(const int share = percent(pdf.density[bin] / peak); share > 0)
      density.push_back({bin, share});
  return density;
}

/** The frames to keep: the first of every `interval` s. */
std::vector<std::size_t> keptFrames(const std::vector<RobotFrame>& frames, double interval)
{
  std::vector<std::size_t> kept;
  double next = 0.0;
  for(std::size_t i = 0; i < frames.size(); ++i)
    if(frames[i].time >= next - 1e-9)
    {
      kept.push_back(i);
      next = (std::floor(frames[i].time / interval + 1e-9) + 1.0) * interval;
    }
  return kept;
}

/** A pose of `team`'s field frame in the global one: team 2's field frame is the global one turned about the centre. */
Pose2f toGlobal(int team, const Pose2f& pose)
{
  return team == 2 ? pose.mirrored() : pose;
}

nlohmann::json robotJson(const MatchRobot& robot, const std::vector<std::size_t>& kept,
                         const StatisticsParameters& parameters)
{
  nlohmann::json j = {{"team", robot.team}, {"number", robot.number}};
  for(const char* key : {"x", "y", "heading", "estimateX", "estimateY", "estimateHeading", "orientationError",
                         "compassError", "side", "flags"})
    j[key] = nlohmann::json::array();
  for(std::size_t i : kept)
  {
    if(i >= robot.track.frames.size())
      break;
    const RobotFrame& f = robot.track.frames[i];
    const Pose2f truth = toGlobal(robot.team, f.truth), estimate = toGlobal(robot.team, f.estimate);
    const bool flipped = f.estimateValid && isFlipped(f.estimate, f.truth, parameters.metresPerRadian);
    j["x"].push_back(milli(truth.translation.x()));
    j["y"].push_back(milli(truth.translation.y()));
    j["heading"].push_back(milli(truth.rotation));
    j["estimateX"].push_back(milli(estimate.translation.x()));
    j["estimateY"].push_back(milli(estimate.translation.y()));
    j["estimateHeading"].push_back(milli(estimate.rotation));
    j["orientationError"].push_back(f.estimateValid
                                        ? nlohmann::json(milli(normalizeAngle(f.estimate.rotation - f.truth.rotation)))
                                        : nlohmann::json());
    j["compassError"].push_back(f.compassValid && f.compassTiles >= parameters.minCompassTiles
                                    ? nlohmann::json(milli(normalizeAngle(f.compassPeak - f.truth.rotation)))
                                    : nlohmann::json());
    j["side"].push_back(milli(f.sideConfidence));
    j["flags"].push_back((f.estimateValid ? ViewerFlags::estimateValid : 0) | (flipped ? ViewerFlags::flipped : 0) |
                         (f.penalized ? ViewerFlags::penalized : 0) | (f.upright ? 0 : ViewerFlags::fallen) |
                         (f.phase == GamePhase::playing ? ViewerFlags::playing : 0));
  }
  return j;
}
} // namespace

std::string cssColour(double blue, double green, double red)
{
  const auto byte = [](double v) { return static_cast<unsigned>(std::clamp(std::lround(v), 0l, 255l)); };
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", byte(red), byte(green), byte(blue));
  return text;
}

CameraSamples::CameraSamples(std::filesystem::path spool, int imageWidth, int jpegQuality)
    : spool_(std::move(spool)), out_(spool_, std::ios::binary | std::ios::trunc), imageWidth_(imageWidth),
      jpegQuality_(jpegQuality)
{
  if(!out_)
    throw std::runtime_error(spool_.string() + ": cannot be written (the camera samples' spool)");
}

std::function<void(const CameraSnapshot&)> CameraSamples::recorder()
{
  return [this](const CameraSnapshot& snapshot) { add(snapshot); };
}

void CameraSamples::flush()
{
  out_.flush();
  if(!out_)
    throw std::runtime_error(spool_.string() + ": cannot be written (the camera samples' spool)");
}

void CameraSamples::add(const CameraSnapshot& s)
{
  if(s.image.empty())
    return;
  cv::Mat bgr = imageToBgr(s.image);
  const double scale = std::min(1.0, static_cast<double>(imageWidth_) / bgr.cols);
  if(scale < 1.0)
    cv::resize(bgr, bgr, cv::Size(), scale, scale, cv::INTER_AREA);
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, jpegQuality_});

  nlohmann::json tiles = nlohmann::json::array(), seen = nlohmann::json::array(), learned = nlohmann::json::array();
  for(std::size_t k = 0; k < s.tiles.tiles.size(); ++k)
  {
    const VisibleTile& t = s.tiles.tiles[k];
    nlohmann::json tile = {t.index};
    for(const Eigen::Vector2f& corner : t.quad)
    {
      tile.push_back(std::lround(corner.x()));
      tile.push_back(std::lround(corner.y()));
    }
    tiles.push_back(tile);
    tileCount_ = std::max(tileCount_, t.index + 1);
    const bool hasHistogram = s.histograms.isValid && k < s.histograms.histograms.size();
    seen.push_back(hasHistogram ? histogramJson(s.histograms.histograms[k]) : nlohmann::json::array());
    const bool known =
        t.index >= 0 && t.index < s.model.size() && s.model.tiles[static_cast<std::size_t>(t.index)].learned;
    learned.push_back(known ? histogramJson(s.model.tiles[static_cast<std::size_t>(t.index)].histogram)
                            : nlohmann::json::array());
  }
  const nlohmann::json sample = {{"robot", s.robot},
                                 {"time", milli(s.time)},
                                 {"width", bgr.cols},
                                 {"height", bgr.rows},
                                 {"cameraWidth", s.image.width},
                                 {"cameraHeight", s.image.height},
                                 {"jpeg", base64Encode(jpeg)},
                                 {"tiles", tiles},
                                 {"seen", seen},
                                 {"learned", learned},
                                 {"pdf", pdfJson(s.pdf)},
                                 {"truth", milli(s.truth.rotation)},
                                 {"estimate", milli(s.estimate.rotation)},
                                 {"peak", milli(s.pdf.peak)},
                                 {"tilesUsed", s.pdf.tilesUsed}};
  out_ << sample.dump() << '\n';
  if(!out_)
    throw std::runtime_error(spool_.string() + ": cannot be written (the camera samples' spool)");
}

nlohmann::json viewerData(const MatchResult& match, const StatisticsParameters& parameters, int tileCount,
                          double trackInterval)
{
  nlohmann::json j = {{"seed", match.seed},         {"scene", match.scene.name},
                      {"scenario", match.scenario}, {"duration", match.simulatedTime},
                      {"field", match.scene.field}, {"trackInterval", trackInterval}};
  const std::vector<std::size_t> kept =
      match.robots.empty() ? std::vector<std::size_t>() : keptFrames(match.robots[0].track.frames, trackInterval);
  nlohmann::json time = nlohmann::json::array(), ballX = nlohmann::json::array(), ballY = nlohmann::json::array();
  for(std::size_t i : kept)
  {
    const RobotFrame& f = match.robots[0].track.frames[i];
    const Eigen::Vector2f ball = match.robots[0].team == 2 ? Eigen::Vector2f(-f.ball) : f.ball;
    time.push_back(milli(f.time));
    ballX.push_back(milli(ball.x()));
    ballY.push_back(milli(ball.y()));
  }
  j["time"] = time;
  j["ball"] = {{"x", ballX}, {"y", ballY}};
  j["robots"] = nlohmann::json::array();
  for(const MatchRobot& robot : match.robots)
    j["robots"].push_back(robotJson(robot, kept, parameters));

  j["events"] = nlohmann::json::array();
  for(const RefereeEvent& e : match.events)
  {
    nlohmann::json event = e;
    event["text"] = eventText(e);
    j["events"].push_back(event);
  }
  j["backdropChanges"] = nlohmann::json::array();
  for(const BackdropChange& c : match.scene.backdrop.changes)
    j["backdropChanges"].push_back({{"from", c.from}, {"to", c.to}, {"photo", c.photo}});

  j["tileColours"] = nlohmann::json::array();
  for(int index = 0; index < tileCount; ++index)
  {
    const cv::Scalar c = tileColour(index);
    j["tileColours"].push_back(cssColour(c[0], c[1], c[2]));
  }
  j["camera"] = nlohmann::json::array();
  return j;
}

void writeViewerData(const std::filesystem::path& file, const MatchResult& match,
                     const StatisticsParameters& parameters, CameraSamples& samples, double trackInterval)
{
  samples.flush();
  const nlohmann::json j = viewerData(match, parameters, samples.tileCount(), trackInterval);
  std::ofstream out(file, std::ios::binary);
  std::ifstream spool(samples.spool(), std::ios::binary);
  if(!spool)
    throw std::runtime_error(samples.spool().string() + ": cannot be read (the camera samples' spool)");
  // An object dumps as {"key":value,...} in its keys' order; "camera" is the spool's lines joined.
  out << '{';
  bool first = true;
  for(const auto& [key, value] : j.items())
  {
    out << (first ? "" : ",") << nlohmann::json(key).dump() << ':';
    first = false;
    if(key != "camera")
    {
      out << value.dump();
      continue;
    }
    out << '[';
    std::string line;
    for(bool firstSample = true; std::getline(spool, line); firstSample = false)
      out << (firstSample ? "" : ",") << line;
    out << ']';
  }
  out << '}';
  if(!out)
    throw std::runtime_error(file.string() + ": cannot be written");
}
} // namespace tessera
