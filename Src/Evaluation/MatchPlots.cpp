#include "Evaluation/MatchPlots.h"

#include "Evaluation/DebugDrawing.h"
#include "Libs/Math/Angle.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace tessera
{
namespace
{
cv::Scalar robotColour(int team, int number)
{
  // Team 1 in blues and cyans, team 2 in reds and oranges; one shade a player.
  static const cv::Scalar blues[] = {{200, 90, 20},   {230, 190, 40}, {140, 60, 60},
                                     {250, 140, 120}, {180, 160, 0},  {120, 40, 20}};
  static const cv::Scalar reds[] = {{30, 30, 210},   {20, 140, 250}, {90, 60, 160},
                                    {120, 120, 250}, {0, 200, 230},  {40, 20, 130}};
  const int k = std::clamp(number, 1, 6) - 1;
  return team == 1 ? blues[k] : reds[k];
}

const cv::Scalar flippedColour(255, 0, 255);

/** The letter that marks where a disturbance happened on the field plot. */
const char* disturbanceMark(DisturbanceType type)
{
  switch(type)
  {
  case DisturbanceType::fall:
    return "x";
  case DisturbanceType::penalty:
    return "P";
  case DisturbanceType::placement:
    return "M";
  case DisturbanceType::mirrorKidnap:
    return "K";
  case DisturbanceType::restart:
    return "R";
  default:
    return "T";
  }
}

Eigen::Vector2f toGlobal(int team, const Eigen::Vector2f& p)
{
  return team == 2 ? Eigen::Vector2f(-p) : p;
}

void drawField(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& file)
{
  const FieldDimensions& f = match.scene.field;
  const float s = 100.f; // px/m
  const int margin = 30, legendRow = 18;
  const int width = static_cast<int>(2.f * f.carpetHalfLength() * s) + 2 * margin;
  const int fieldHeight = static_cast<int>(2.f * f.carpetHalfWidth() * s) + 2 * margin;
  const int height = fieldHeight + legendRow * (static_cast<int>(match.robots.size()) + 2);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(60, 60, 60));
  const auto px = [&](const Eigen::Vector2f& p)
  {
    return cv::Point(static_cast<int>(std::lround(margin + (p.x() + f.carpetHalfLength()) * s)),
                     static_cast<int>(std::lround(margin + (f.carpetHalfWidth() - p.y()) * s)));
  };
  cv::rectangle(img, px({-f.carpetHalfLength(), f.carpetHalfWidth()}), px({f.carpetHalfLength(), -f.carpetHalfWidth()}),
                cv::Scalar(50, 120, 50), cv::FILLED);
  const cv::Scalar white(235, 235, 235);
  const int lw = std::max(1, static_cast<int>(f.lineWidth * s));
  const float hl = f.halfLength() - 0.5f * f.lineWidth, hw = f.halfWidth() - 0.5f * f.lineWidth;
  cv::rectangle(img, px({-hl, hw}), px({hl, -hw}), white, lw);
  cv::line(img, px({0.f, hw}), px({0.f, -hw}), white, lw);
  cv::circle(img, px({0.f, 0.f}), static_cast<int>(f.centreCircleRadius * s), white, lw, cv::LINE_AA);
  for(const float side : {-1.f, 1.f})
  {
    const float inner = side * (hl - f.penaltyAreaLength);
    cv::rectangle(img, px({side * hl, 0.5f * f.penaltyAreaWidth}), px({inner, -0.5f * f.penaltyAreaWidth}), white, lw);
    const cv::Scalar goal = f.goalColour == GoalColour::yellow ? cv::Scalar(0, 220, 240) : white;
    const float x = side * f.halfLength(), back = side * (f.halfLength() + f.goalDepth), y = f.goalPostY();
    cv::line(img, px({x, y}), px({back, y}), goal, 2);
    cv::line(img, px({back, y}), px({back, -y}), goal, 2);
    cv::line(img, px({back, -y}), px({x, -y}), goal, 2);
    cv::circle(img, px({x, y}), static_cast<int>(f.goalPostRadius * s) + 1, goal, cv::FILLED, cv::LINE_AA);
    cv::circle(img, px({x, -y}), static_cast<int>(f.goalPostRadius * s) + 1, goal, cv::FILLED, cv::LINE_AA);
  }
  cv::putText(img, "team 1 attacks ->", cv::Point(margin, margin - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45, white, 1,
              cv::LINE_AA);

  for(const MatchRobot& robot : match.robots)
  {
    const cv::Scalar colour = robotColour(robot.team, robot.number);
    const std::vector<RobotFrame>& frames = robot.track.frames;
    std::vector<cv::Point> segment;
    auto flush = [&]()
    {
      if(segment.size() >= 2)
        cv::polylines(img, segment, false, colour, 2, cv::LINE_AA);
      segment.clear();
    };
    for(std::size_t i = 0; i < frames.size(); ++i)
    {
      const RobotFrame& fr = frames[i];
      if(fr.penalized)
      {
        flush();
        continue;
      }
      const Eigen::Vector2f p = toGlobal(robot.team, fr.truth.translation);
      if(!segment.empty() && i > 0 && (fr.truth.translation - frames[i - 1].truth.translation).norm() > 0.3f)
        flush(); // a jump: placed by the referee
      segment.push_back(px(p));
      if(fr.estimateValid && i % 3 == 0)
      {
        const bool flipped = isFlipped(fr.estimate, fr.truth, parameters.metresPerRadian);
        cv::circle(img, px(toGlobal(robot.team, fr.estimate.translation)), 1,
                   flipped ? flippedColour : colour * 0.6 + cv::Scalar(100, 100, 100), cv::FILLED);
      }
    }
    flush();
    for(const Disturbance& d : robot.track.disturbances)
    {
      auto at = std::lower_bound(frames.begin(), frames.end(), d.start,
                                 [](const RobotFrame& fr, double t) { return fr.time < t; });
      if(at == frames.begin() || frames.empty())
        continue;
      const Eigen::Vector2f p = toGlobal(robot.team, std::prev(at)->truth.translation);
      const char* mark = disturbanceMark(d.type);
      cv::putText(img, mark, px(p) + cv::Point(-4, 4), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3,
                  cv::LINE_AA);
      cv::putText(img, mark, px(p) + cv::Point(-4, 4), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
    }
  }
  int y = fieldHeight + 4;
  for(const MatchRobot& robot : match.robots)
  {
    y += legendRow;
    const cv::Scalar colour = robotColour(robot.team, robot.number);
    cv::line(img, cv::Point(margin, y - 4), cv::Point(margin + 30, y - 4), colour, 2, cv::LINE_AA);
    cv::circle(img, cv::Point(margin + 45, y - 4), 2, colour * 0.6 + cv::Scalar(100, 100, 100), cv::FILLED);
    cv::putText(img,
                "team " + std::to_string(robot.team) + " #" + std::to_string(robot.number) +
                    ": true path (line), estimate (dots)",
                cv::Point(margin + 60, y), cv::FONT_HERSHEY_SIMPLEX, 0.42, white, 1, cv::LINE_AA);
  }
  y += legendRow;
  cv::circle(img, cv::Point(margin + 45, y - 4), 2, flippedColour, cv::FILLED);
  cv::putText(img,
              std::string("flipped estimate;  x fall, P penalty, M placement") +
                  (match.scene.match.ambiguity.enabled ? ", K kidnap, R restart, T turned get-up" : "") +
                  " (where it happened); global frame",
              cv::Point(margin + 60, y), cv::FONT_HERSHEY_SIMPLEX, 0.42, white, 1, cv::LINE_AA);
  cv::imwrite(file.string(), img);
}

void drawTimeline(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& file)
{
  const int width = 1400, left = 70, right = 20, top = 40, panel = 210, errorHeight = 120, sideHeight = 50;
  const int plotWidth = width - left - right;
  const int height = top + panel * static_cast<int>(match.robots.size()) + 40;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const double duration = std::max(1.0, match.simulatedTime);
  const auto tx = [&](double t) { return left + static_cast<int>(std::lround(t / duration * plotWidth)); };
  const cv::Scalar black(0, 0, 0), grey(150, 150, 150), light(235, 235, 235);

  // Spans that are not PLAYING, from the referee's phase events.
  std::vector<std::pair<double, double>> notPlaying;
  double since = 0.0;
  bool playing = false;
  for(const RefereeEvent& e : match.events)
    if(e.type == RefereeEventType::phase)
    {
      const bool nowPlaying = e.what == RefereeDetail::playing;
      if(nowPlaying && !playing)
        notPlaying.push_back({since, e.time});
      if(!nowPlaying && playing)
        since = e.time;
      playing = nowPlaying;
    }
  if(!playing)
    notPlaying.push_back({since, duration});

  cv::putText(img,
              match.scene.name + ", scenario " + match.scenario + ", seed " + std::to_string(match.seed) +
                  ": orientation error of the estimate (dots; magenta: flipped) and of the compass peak (grey), "
                  "side confidence (line)",
              cv::Point(left, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  cv::putText(img,
              std::string("shaded: grey not PLAYING, orange penalized, red fallen, blue backdrop change; green line "
                          "goal, purple placement") +
                  (match.scene.match.ambiguity.enabled
                       ? "; ambiguity events: magenta mirror kidnap, black restart, brown turned get-up"
                       : ""),
              cv::Point(left, 35), cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  for(std::size_t r = 0; r < match.robots.size(); ++r)
  {
    const MatchRobot& robot = match.robots[r];
    const int y0 = top + static_cast<int>(r) * panel + 15;
    const int sideTop = y0 + errorHeight + 10;
    const cv::Rect errorBox(left, y0, plotWidth, errorHeight), sideBox(left, sideTop, plotWidth, sideHeight);
    auto shade = [&](double a, double b, const cv::Scalar& c)
    {
      for(const cv::Rect& box : {errorBox, sideBox})
        cv::rectangle(img, cv::Rect(cv::Point(tx(a), box.y), cv::Point(std::max(tx(a) + 1, tx(b)), box.y + box.height)),
                      c, cv::FILLED);
    };
    for(const auto& [a, b] : notPlaying)
      shade(a, b, light);
    for(const BackdropChange& c : match.scene.backdrop.changes)
      shade(c.from, std::min<double>(c.to, duration), cv::Scalar(250, 225, 200));
    for(const Disturbance& d : robot.track.disturbances)
      if(d.type == DisturbanceType::fall || d.type == DisturbanceType::penalty ||
         d.type == DisturbanceType::turnedGetUp)
        shade(d.start, d.end < 0.0 ? duration : d.end,
              d.type == DisturbanceType::penalty ? cv::Scalar(170, 215, 255) : cv::Scalar(190, 190, 255));
    for(const Disturbance& d : robot.track.disturbances)
    {
      // Instant events, and the moment a turned get-up turned the robot.
      const double at = d.type == DisturbanceType::turnedGetUp ? d.end : d.start;
      const cv::Scalar colour = d.type == DisturbanceType::placement      ? cv::Scalar(200, 50, 150)
                                : d.type == DisturbanceType::mirrorKidnap ? cv::Scalar(255, 0, 255)
                                : d.type == DisturbanceType::restart      ? cv::Scalar(0, 0, 0)
                                                                          : cv::Scalar(30, 60, 140);
      if(d.type != DisturbanceType::fall && d.type != DisturbanceType::penalty)
        cv::line(img, cv::Point(tx(at), y0), cv::Point(tx(at), sideTop + sideHeight), colour,
                 d.type == DisturbanceType::placement ? 1 : 2);
    }
    for(const RefereeEvent& e : match.events)
      if(e.type == RefereeEventType::goal)
        cv::line(img, cv::Point(tx(e.time), y0), cv::Point(tx(e.time), sideTop + sideHeight), cv::Scalar(0, 160, 0), 2);

    // Axes.
    const auto ey = [&](float degrees)
    { return y0 + static_cast<int>(std::lround((180.f - degrees) / 360.f * errorHeight)); };
    const auto sy = [&](float c) { return sideTop + static_cast<int>(std::lround((1.f - c) * sideHeight)); };
    for(const float d : {-180.f, -90.f, 0.f, 90.f, 180.f})
    {
      cv::line(img, cv::Point(left, ey(d)), cv::Point(left + plotWidth, ey(d)),
               d == 0.f ? grey : cv::Scalar(215, 215, 215), 1);
      cv::putText(img, std::to_string(static_cast<int>(d)), cv::Point(left - 38, ey(d) + 4), cv::FONT_HERSHEY_SIMPLEX,
                  0.35, black, 1, cv::LINE_AA);
    }
    for(const float c : {0.f, 0.5f, 1.f})
    {
      cv::line(img, cv::Point(left, sy(c)), cv::Point(left + plotWidth, sy(c)), cv::Scalar(215, 215, 215), 1);
      cv::putText(img, c == 0.5f ? "0.5" : std::to_string(static_cast<int>(c)), cv::Point(left - 30, sy(c) + 4),
                  cv::FONT_HERSHEY_SIMPLEX, 0.35, black, 1, cv::LINE_AA);
    }
    cv::rectangle(img, errorBox, grey, 1);
    cv::rectangle(img, sideBox, grey, 1);
    cv::putText(img, "team " + std::to_string(robot.team) + " #" + std::to_string(robot.number) + "  error (deg)",
                cv::Point(left, y0 - 3), cv::FONT_HERSHEY_SIMPLEX, 0.42, black, 1, cv::LINE_AA);
    cv::putText(img, "side confidence", cv::Point(left, sideTop - 2), cv::FONT_HERSHEY_SIMPLEX, 0.35, black, 1,
                cv::LINE_AA);

    const cv::Scalar colour = robotColour(robot.team, robot.number);
    std::vector<cv::Point> side;
    for(const RobotFrame& f : robot.track.frames)
    {
      const int x = tx(f.time);
      if(f.compassValid && f.compassTiles >= parameters.minCompassTiles)
        img.at<cv::Vec3b>(ey(radToDeg(normalizeAngle(f.compassPeak - f.truth.rotation))), std::min(x, width - 1)) =
            cv::Vec3b(150, 150, 150);
      if(f.estimateValid)
      {
        const bool flipped = isFlipped(f.estimate, f.truth, parameters.metresPerRadian);
        cv::circle(img, cv::Point(x, ey(radToDeg(normalizeAngle(f.estimate.rotation - f.truth.rotation)))), 1,
                   flipped ? flippedColour : colour, cv::FILLED);
      }
      if(side.empty() || side.back().x != x)
        side.push_back(cv::Point(x, sy(std::clamp(f.sideConfidence, 0.f, 1.f))));
    }
    if(side.size() >= 2)
      cv::polylines(img, side, false, colour, 1, cv::LINE_AA);
  }
  // Time axis.
  const double step = duration <= 30 ? 5 : duration <= 120 ? 10 : duration <= 600 ? 60 : 120;
  const int axisY = top + panel * static_cast<int>(match.robots.size()) + 10;
  for(double t = 0.0; t <= duration + 1e-9; t += step)
  {
    cv::line(img, cv::Point(tx(t), axisY - 6), cv::Point(tx(t), axisY), black, 1);
    cv::putText(img, std::to_string(static_cast<int>(t)) + " s", cv::Point(tx(t) - 12, axisY + 14),
                cv::FONT_HERSHEY_SIMPLEX, 0.35, black, 1, cv::LINE_AA);
  }
  cv::imwrite(file.string(), img);
}

void drawCamera(const MatchResult& match, const std::filesystem::path& file)
{
  const CameraSnapshot& s = match.snapshot;
  const int scale = s.image.width < 640 ? 2 : 1;
  cv::Mat camera = imageToBgr(s.image);
  if(scale != 1)
    cv::resize(camera, camera, cv::Size(), scale, scale, cv::INTER_NEAREST);
  drawTiles(camera, s.tiles, scale);

  // Tiles in image order, left to right (decreasing bearing).
  std::vector<std::size_t> order;
  for(std::size_t i = s.tiles.tiles.size(); i-- > 0;)
    order.push_back(i);
  const int cellWidth = 128, cellHeight = 92, header = 44, densityHeight = 130;
  const int perRow = std::max(1, camera.cols / cellWidth);
  const int rows = std::max(
      1, static_cast<int>((order.size() + static_cast<std::size_t>(perRow) - 1) / static_cast<std::size_t>(perRow)));
  cv::Mat picture(header + camera.rows + rows * cellHeight + densityHeight + 20, camera.cols, CV_8UC3,
                  cv::Scalar(70, 70, 70));
  camera.copyTo(picture(cv::Rect(0, header, camera.cols, camera.rows)));
  const cv::Scalar white(255, 255, 255);
  const MatchRobot& robot = match.robots[static_cast<std::size_t>(s.robot)];
  std::ostringstream title;
  title << std::fixed << std::setprecision(1) << "t = " << s.time << " s, team " << robot.team << " #" << robot.number
        << ": heading true " << radToDeg(s.truth.rotation) << ", estimated " << radToDeg(s.estimate.rotation)
        << ", compass peak " << radToDeg(s.pdf.peak) << " deg; " << s.pdf.tilesUsed << " tiles";
  cv::putText(picture, title.str(), cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, white, 1, cv::LINE_AA);
  cv::putText(picture, "below: each tile's histogram seen now (left) beside the learned one at that index (right)",
              cv::Point(6, 36), cv::FONT_HERSHEY_SIMPLEX, 0.4, white, 1, cv::LINE_AA);

  for(std::size_t k = 0; k < order.size() && s.histograms.isValid; ++k)
  {
    const VisibleTile& t = s.tiles.tiles[order[k]];
    const cv::Point origin(static_cast<int>(k % static_cast<std::size_t>(perRow)) * cellWidth,
                           header + camera.rows + static_cast<int>(k / static_cast<std::size_t>(perRow)) * cellHeight);
    const cv::Rect frame(origin.x + 3, origin.y + 3, cellWidth - 6, cellHeight - 6);
    cv::rectangle(picture, frame, tileColour(t.index), 2);
    cv::putText(picture, std::to_string(t.index), origin + cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                tileColour(t.index), 1, cv::LINE_AA);
    const int barsWidth = (frame.width - 12) / 2;
    const cv::Rect seen(frame.x + 4, frame.y + 20, barsWidth, frame.height - 26);
    const cv::Rect learned(frame.x + 8 + barsWidth, frame.y + 20, barsWidth, frame.height - 26);
    drawHistogram(picture, seen, s.histograms.histograms[order[k]]);
    const bool known =
        t.index >= 0 && t.index < s.model.size() && s.model.tiles[static_cast<std::size_t>(t.index)].learned;
    if(known)
      drawHistogram(picture, learned, s.model.tiles[static_cast<std::size_t>(t.index)].histogram);
    else
      cv::putText(picture, "not learned", cv::Point(learned.x, learned.y + learned.height / 2),
                  cv::FONT_HERSHEY_SIMPLEX, 0.32, white, 1, cv::LINE_AA);
  }

  // The density over orientation, -180 .. 180 degrees, with the truth, its mirror, the estimate and the peak.
  const int y0 = header + camera.rows + rows * cellHeight + 10, left = 30, plotWidth = camera.cols - 2 * left;
  const cv::Rect box(left, y0 + 14, plotWidth, densityHeight - 30);
  cv::rectangle(picture, box, cv::Scalar(120, 120, 120), 1);
  const auto dx = [&](float radians)
  { return left + static_cast<int>(std::lround((radToDeg(normalizeAngle(radians)) + 180.f) / 360.f * plotWidth)); };
  float peak = 0.f;
  for(float v : s.pdf.density)
    peak = std::max(peak, v);
  std::vector<cv::Point> curve;
  for(int deg = -180; deg < 180; ++deg)
  {
    const float v = s.pdf.density[static_cast<std::size_t>((deg + 360) % 360)];
    curve.push_back(
        cv::Point(dx(degToRad(static_cast<float>(deg))),
                  box.y + box.height - static_cast<int>(std::lround(peak > 0.f ? v / peak * box.height : 0.f))));
  }
  cv::polylines(picture, curve, false, white, 1, cv::LINE_AA);
  const auto marker = [&](float angle, const cv::Scalar& c, const std::string& label, int row)
  {
    cv::line(picture, cv::Point(dx(angle), box.y), cv::Point(dx(angle), box.y + box.height), c, 1);
    const int x = dx(angle) + 3 > box.x + box.width - 60 ? dx(angle) - 60 : dx(angle) + 3; // stay inside the picture
    cv::putText(picture, label, cv::Point(x, box.y + 12 + 12 * row), cv::FONT_HERSHEY_SIMPLEX, 0.35, c, 1, cv::LINE_AA);
  };
  marker(s.truth.rotation, cv::Scalar(0, 220, 0), "true", 0);
  marker(s.truth.rotation + pi, cv::Scalar(60, 60, 255), "mirror", 0);
  marker(s.estimate.rotation, cv::Scalar(255, 180, 60), "estimate", 1);
  marker(s.pdf.peak, cv::Scalar(0, 230, 255), "peak", 2);
  cv::putText(picture, "OrientationPDF over -180 .. 180 deg (team frame)", cv::Point(left, y0 + 8),
              cv::FONT_HERSHEY_SIMPLEX, 0.4, white, 1, cv::LINE_AA);
  cv::imwrite(file.string(), picture);
}

void writeTracks(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& file)
{
  std::ofstream out(file);
  out << "team,number,time,phase,penalized,upright,true_x,true_y,true_rotation,estimate_x,estimate_y,"
         "estimate_rotation,estimate_valid,flipped,side_confidence,compass_valid,compass_tiles,compass_peak,"
         "compass_true_mass,ball_x,ball_y\n";
  out << std::setprecision(6);
  for(const MatchRobot& robot : match.robots)
    for(const RobotFrame& f : robot.track.frames)
      out << robot.team << ',' << robot.number << ',' << f.time << ',' << enumName(f.phase) << ',' << f.penalized
          << ',' << f.upright << ',' << f.truth.translation.x() << ',' << f.truth.translation.y() << ','
          << f.truth.rotation << ',' << f.estimate.translation.x() << ',' << f.estimate.translation.y() << ','
          << f.estimate.rotation << ',' << f.estimateValid << ','
          << isFlipped(f.estimate, f.truth, parameters.metresPerRadian) << ',' << f.sideConfidence << ','
          << f.compassValid << ',' << f.compassTiles << ',' << f.compassPeak << ',' << f.compassTrueMass << ','
          << f.ball.x() << ',' << f.ball.y() << '\n';
  if(!out)
    throw std::runtime_error(file.string() + ": cannot be written");
}
} // namespace

void writeMatchPlots(const MatchResult& match, const StatisticsParameters& parameters,
                     const std::filesystem::path& directory)
{
  std::filesystem::create_directories(directory);
  drawField(match, parameters, directory / "field.png");
  drawTimeline(match, parameters, directory / "timeline.png");
  if(match.snapshot.valid)
    drawCamera(match, directory / "camera.png");
  writeTracks(match, parameters, directory / "tracks.csv");
}
} // namespace tessera
