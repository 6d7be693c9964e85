#include "Evaluation/MatchReport.h"

#include "Evaluation/DebugDrawing.h"
#include "Libs/Math/Angle.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace tessera
{
namespace
{
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/** A headline number: where it sits in a team's entry of a match, and how to show it. */
struct Headline
{
  const char* key;
  const char* label;
  const char* path; // JSON pointer into a team entry
  enum Unit { share, metres, radians, seconds, count } unit;
};

const std::vector<Headline>& headlines()
{
  static const std::vector<Headline> list = {
      {"correctShare", "correct direction", "/statistics/correctShare", Headline::share},
      {"flippedShare", "flipped", "/statistics/flippedShare", Headline::share},
      {"positionErrorMedian", "position error median", "/statistics/positionError/median", Headline::metres},
      {"positionErrorP95", "position error p95", "/statistics/positionError/p95", Headline::metres},
      {"orientationErrorMedian", "orientation error median", "/statistics/orientationError/median", Headline::radians},
      {"orientationErrorP95", "orientation error p95", "/statistics/orientationError/p95", Headline::radians},
      {"compassPeakErrorMedian", "compass peak error median", "/statistics/compassPeakError/median", Headline::radians},
      {"compassPeakErrorP95", "compass peak error p95", "/statistics/compassPeakError/p95", Headline::radians},
      {"compassRejectsMirror", "compass rejects mirror", "/statistics/compassRejectsMirror", Headline::share},
      {"compassFrameShare", "frames with enough tiles", "/statistics/compassFrameShare", Headline::share},
      {"recoveryRate", "recovered after disturbance", "/statistics/recoveryRate", Headline::share},
      {"recoveryTimeMedian", "recovery time median", "/statistics/recoveryTime/median", Headline::seconds},
      {"disturbances", "falls + penalties + placements", "/disturbances", Headline::count},
      {"falls", "falls", "/statistics/falls", Headline::count},
      {"penalties", "penalties", "/statistics/penalties", Headline::count},
      {"goals", "goals", "/goals", Headline::count},
      {"ownGoals", "own goals", "/ownGoals", Headline::count},
      {"ownGoalsWhileFlipped", "own goals while flipped", "/ownGoalsWhileFlipped", Headline::count}};
  return list;
}

double number(const nlohmann::json& j, const char* pointer)
{
  const nlohmann::json::json_pointer p(pointer);
  if(!j.contains(p) || !j.at(p).is_number())
    return nan;
  return j.at(p).get<double>();
}

std::string format(double value, Headline::Unit unit)
{
  if(!std::isfinite(value))
    return "–";
  std::ostringstream s;
  s << std::fixed;
  switch(unit)
  {
  case Headline::share: s << std::setprecision(1) << 100.0 * value << " %"; break;
  case Headline::metres: s << std::setprecision(3) << value << " m"; break;
  case Headline::radians: s << std::setprecision(1) << value * 180.0 / pi << "°"; break;
  case Headline::seconds: s << std::setprecision(1) << value << " s"; break;
  default: s << std::setprecision(value == std::floor(value) ? 0 : 2) << value; break;
  }
  return s.str();
}

nlohmann::json spread(const std::vector<double>& values)
{
  std::vector<double> v;
  for(double x : values)
    if(std::isfinite(x))
      v.push_back(x);
  nlohmann::json j = {{"n", v.size()}, {"mean", nullptr}, {"sd", nullptr}, {"min", nullptr}, {"max", nullptr}};
  if(v.empty())
    return j;
  double mean = 0.0;
  for(double x : v)
    mean += x / static_cast<double>(v.size());
  double sq = 0.0;
  for(double x : v)
    sq += (x - mean) * (x - mean);
  j["mean"] = mean;
  j["sd"] = v.size() > 1 ? std::sqrt(sq / static_cast<double>(v.size() - 1)) : 0.0;
  j["min"] = *std::min_element(v.begin(), v.end());
  j["max"] = *std::max_element(v.begin(), v.end());
  return j;
}

std::string groupName(const std::string& group) { return group == "all" ? "all robots" : "team " + group.substr(4); }

/** "mean ± sd" of a spread entry in the headline's unit. */
std::string formatSpread(const nlohmann::json& s, Headline::Unit unit, bool range = false)
{
  if(!s.contains("mean") || !s["mean"].is_number())
    return "–";
  std::string text = format(s["mean"].get<double>(), unit);
  if(s["n"].get<int>() > 1)
    text += " ± " + format(s["sd"].get<double>(), unit);
  if(range && s["n"].get<int>() > 1)
    text += " [" + format(s["min"].get<double>(), unit) + ", " + format(s["max"].get<double>(), unit) + "]";
  return text;
}

std::string markdownTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows)
{
  std::string out = "|";
  for(const std::string& h : head)
    out += " " + h + " |";
  out += "\n|";
  for(std::size_t i = 0; i < head.size(); ++i)
    out += i == 0 ? "---|" : "--:|";
  out += "\n";
  for(const auto& row : rows)
  {
    out += "|";
    for(const std::string& cell : row)
      out += " " + cell + " |";
    out += "\n";
  }
  return out;
}

std::size_t displayWidth(const std::string& s)
{
  std::size_t n = 0;
  for(unsigned char c : s)
    n += (c & 0xC0) != 0x80 ? 1 : 0; // count UTF-8 code points
  return n;
}

std::string alignedTable(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows)
{
  std::vector<std::size_t> width(head.size(), 0);
  for(std::size_t c = 0; c < head.size(); ++c)
  {
    width[c] = displayWidth(head[c]);
    for(const auto& row : rows)
      width[c] = std::max(width[c], displayWidth(row[c]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for(std::size_t c = 0; c < cells.size(); ++c)
    {
      const std::string pad(width[c] - displayWidth(cells[c]), ' ');
      out += c == 0 ? cells[c] + pad : "  " + pad + cells[c];
    }
    return out + "\n";
  };
  std::string out = line(head);
  std::size_t total = 0;
  for(std::size_t w : width)
    total += w + 2;
  out += std::string(total - 2, '-') + "\n";
  for(const auto& row : rows)
    out += line(row);
  return out;
}

// ---- plots -------------------------------------------------------------------------------

cv::Scalar robotColour(int team, int number)
{
  // Team 1 in blues and cyans, team 2 in reds and oranges; one shade a player.
  static const cv::Scalar blues[] = {{200, 90, 20}, {230, 190, 40}, {140, 60, 60}, {250, 140, 120}, {180, 160, 0}, {120, 40, 20}};
  static const cv::Scalar reds[] = {{30, 30, 210}, {20, 140, 250}, {90, 60, 160}, {120, 120, 250}, {0, 200, 230}, {40, 20, 130}};
  const int k = std::clamp(number, 1, 6) - 1;
  return team == 1 ? blues[k] : reds[k];
}

const cv::Scalar flippedColour(255, 0, 255);

Eigen::Vector2f toGlobal(int team, const Eigen::Vector2f& p) { return team == 2 ? Eigen::Vector2f(-p) : p; }

void drawField(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& file)
{
  const FieldDimensions& f = match.scene.field;
  const float s = 100.f; // px/m
  const int margin = 30, legendRow = 18;
  const int width = static_cast<int>(2.f * f.carpetHalfLength() * s) + 2 * margin;
  const int fieldHeight = static_cast<int>(2.f * f.carpetHalfWidth() * s) + 2 * margin;
  const int height = fieldHeight + legendRow * (static_cast<int>(match.robots.size()) + 2);
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(60, 60, 60));
  const auto px = [&](const Eigen::Vector2f& p) {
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
  cv::putText(img, "team 1 attacks ->", cv::Point(margin, margin - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45, white, 1, cv::LINE_AA);

  for(const MatchRobot& robot : match.robots)
  {
    const cv::Scalar colour = robotColour(robot.team, robot.number);
    const std::vector<RobotFrame>& frames = robot.track.frames;
    std::vector<cv::Point> segment;
    auto flush = [&]() {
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
        cv::circle(img, px(toGlobal(robot.team, fr.estimate.translation)), 1, flipped ? flippedColour : colour * 0.6 + cv::Scalar(100, 100, 100),
                   cv::FILLED);
      }
    }
    flush();
    for(const Disturbance& d : robot.track.disturbances)
    {
      auto at = std::lower_bound(frames.begin(), frames.end(), d.start, [](const RobotFrame& fr, double t) { return fr.time < t; });
      if(at == frames.begin() || frames.empty())
        continue;
      const Eigen::Vector2f p = toGlobal(robot.team, std::prev(at)->truth.translation);
      const char* mark = d.type == DisturbanceType::fall ? "x" : d.type == DisturbanceType::penalty ? "P" : "M";
      cv::putText(img, mark, px(p) + cv::Point(-4, 4), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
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
    cv::putText(img, "team " + std::to_string(robot.team) + " #" + std::to_string(robot.number) +
                         ": true path (line), estimate (dots)",
                cv::Point(margin + 60, y), cv::FONT_HERSHEY_SIMPLEX, 0.42, white, 1, cv::LINE_AA);
  }
  y += legendRow;
  cv::circle(img, cv::Point(margin + 45, y - 4), 2, flippedColour, cv::FILLED);
  cv::putText(img, "flipped estimate;  x fall, P penalty, M placement (where it happened); global frame", cv::Point(margin + 60, y),
              cv::FONT_HERSHEY_SIMPLEX, 0.42, white, 1, cv::LINE_AA);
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

  cv::putText(img, match.scene.name + ", scenario " + match.scenario + ", seed " + std::to_string(match.seed) +
                       ": orientation error of the estimate (dots; magenta: flipped) and of the compass peak (grey), "
                       "side confidence (line)",
              cv::Point(left, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv::LINE_AA);
  cv::putText(img, "shaded: grey not PLAYING, orange penalized, red fallen, blue backdrop change; green line goal, "
                   "purple placement",
              cv::Point(left, 35), cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1, cv::LINE_AA);
  for(std::size_t r = 0; r < match.robots.size(); ++r)
  {
    const MatchRobot& robot = match.robots[r];
    const int y0 = top + static_cast<int>(r) * panel + 15;
    const int sideTop = y0 + errorHeight + 10;
    const cv::Rect errorBox(left, y0, plotWidth, errorHeight), sideBox(left, sideTop, plotWidth, sideHeight);
    auto shade = [&](double a, double b, const cv::Scalar& c) {
      for(const cv::Rect& box : {errorBox, sideBox})
        cv::rectangle(img, cv::Rect(cv::Point(tx(a), box.y), cv::Point(std::max(tx(a) + 1, tx(b)), box.y + box.height)), c,
                      cv::FILLED);
    };
    for(const auto& [a, b] : notPlaying)
      shade(a, b, light);
    for(const BackdropChange& c : match.scene.backdrop.changes)
      shade(c.from, std::min<double>(c.to, duration), cv::Scalar(250, 225, 200));
    for(const Disturbance& d : robot.track.disturbances)
      if(d.type != DisturbanceType::placement)
        shade(d.start, d.end < 0.0 ? duration : d.end,
              d.type == DisturbanceType::penalty ? cv::Scalar(170, 215, 255) : cv::Scalar(190, 190, 255));
    for(const Disturbance& d : robot.track.disturbances)
      if(d.type == DisturbanceType::placement)
        cv::line(img, cv::Point(tx(d.start), y0), cv::Point(tx(d.start), sideTop + sideHeight), cv::Scalar(200, 50, 150), 1);
    for(const RefereeEvent& e : match.events)
      if(e.type == RefereeEventType::goal)
        cv::line(img, cv::Point(tx(e.time), y0), cv::Point(tx(e.time), sideTop + sideHeight), cv::Scalar(0, 160, 0), 2);

    // Axes.
    const auto ey = [&](float degrees) { return y0 + static_cast<int>(std::lround((180.f - degrees) / 360.f * errorHeight)); };
    const auto sy = [&](float c) { return sideTop + static_cast<int>(std::lround((1.f - c) * sideHeight)); };
    for(const float d : {-180.f, -90.f, 0.f, 90.f, 180.f})
    {
      cv::line(img, cv::Point(left, ey(d)), cv::Point(left + plotWidth, ey(d)), d == 0.f ? grey : cv::Scalar(215, 215, 215), 1);
      cv::putText(img, std::to_string(static_cast<int>(d)), cv::Point(left - 38, ey(d) + 4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                  black, 1, cv::LINE_AA);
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
    cv::putText(img, "side confidence", cv::Point(left, sideTop - 2), cv::FONT_HERSHEY_SIMPLEX, 0.35, black, 1, cv::LINE_AA);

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
    cv::putText(img, std::to_string(static_cast<int>(t)) + " s", cv::Point(tx(t) - 12, axisY + 14), cv::FONT_HERSHEY_SIMPLEX,
                0.35, black, 1, cv::LINE_AA);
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
  const int rows = std::max(1, static_cast<int>((order.size() + static_cast<std::size_t>(perRow) - 1) / static_cast<std::size_t>(perRow)));
  cv::Mat picture(header + camera.rows + rows * cellHeight + densityHeight + 20, camera.cols, CV_8UC3, cv::Scalar(70, 70, 70));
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
    const bool known = t.index >= 0 && t.index < s.model.size() && s.model.tiles[static_cast<std::size_t>(t.index)].learned;
    if(known)
      drawHistogram(picture, learned, s.model.tiles[static_cast<std::size_t>(t.index)].histogram);
    else
      cv::putText(picture, "not learned", cv::Point(learned.x, learned.y + learned.height / 2), cv::FONT_HERSHEY_SIMPLEX,
                  0.32, white, 1, cv::LINE_AA);
  }

  // The density over orientation, -180 .. 180 degrees, with the truth, its mirror, the estimate and the peak.
  const int y0 = header + camera.rows + rows * cellHeight + 10, left = 30, plotWidth = camera.cols - 2 * left;
  const cv::Rect box(left, y0 + 14, plotWidth, densityHeight - 30);
  cv::rectangle(picture, box, cv::Scalar(120, 120, 120), 1);
  const auto dx = [&](float radians) {
    return left + static_cast<int>(std::lround((radToDeg(normalizeAngle(radians)) + 180.f) / 360.f * plotWidth));
  };
  float peak = 0.f;
  for(float v : s.pdf.density)
    peak = std::max(peak, v);
  std::vector<cv::Point> curve;
  for(int deg = -180; deg < 180; ++deg)
  {
    const float v = s.pdf.density[static_cast<std::size_t>((deg + 360) % 360)];
    curve.push_back(cv::Point(dx(degToRad(static_cast<float>(deg))),
                              box.y + box.height - static_cast<int>(std::lround(peak > 0.f ? v / peak * box.height : 0.f))));
  }
  cv::polylines(picture, curve, false, white, 1, cv::LINE_AA);
  const auto marker = [&](float angle, const cv::Scalar& c, const std::string& label, int row) {
    cv::line(picture, cv::Point(dx(angle), box.y), cv::Point(dx(angle), box.y + box.height), c, 1);
    const int x = dx(angle) + 3 > box.x + box.width - 60 ? dx(angle) - 60 : dx(angle) + 3; // stay inside the picture
    cv::putText(picture, label, cv::Point(x, box.y + 12 + 12 * row), cv::FONT_HERSHEY_SIMPLEX, 0.35, c, 1, cv::LINE_AA);
  };
  marker(s.truth.rotation, cv::Scalar(0, 220, 0), "true", 0);
  marker(s.truth.rotation + pi, cv::Scalar(60, 60, 255), "mirror", 0);
  marker(s.estimate.rotation, cv::Scalar(255, 180, 60), "estimate", 1);
  marker(s.pdf.peak, cv::Scalar(0, 230, 255), "peak", 2);
  cv::putText(picture, "OrientationPDF over -180 .. 180 deg (team frame)", cv::Point(left, y0 + 8), cv::FONT_HERSHEY_SIMPLEX,
              0.4, white, 1, cv::LINE_AA);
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

nlohmann::json matchJson(const MatchResult& match, const StatisticsParameters& parameters)
{
  nlohmann::json j;
  j["seed"] = match.seed;
  j["scene"] = match.scene.name;
  j["scenario"] = match.scenario;
  j["robotConfig"] = match.robotConfig;
  j["location"] = match.location;
  j["rules"] = match.scene.match;
  j["simulatedTime"] = match.simulatedTime;
  j["score"] = {match.score[0], match.score[1]};
  j["ownGoals"] = {match.ownGoals[0], match.ownGoals[1]};
  // Own goals by a robot that believed in the wrong playing direction, per team against.
  int ownGoalsWhileFlipped[2] = {0, 0};
  // (A defender's deflection of a shot on target counts for the attackers but is no own goal.)
  for(const RefereeEvent& e : match.events)
    if(e.type == RefereeEventType::goal && e.what == RefereeDetail::ownGoal && e.robot >= 0)
    {
      const MatchRobot& toucher = match.robots[static_cast<std::size_t>(e.robot)];
      if(flippedAt(toucher.track, e.time, parameters.metresPerRadian))
        ++ownGoalsWhileFlipped[toucher.team - 1];
    }
  j["robots"] = nlohmann::json::array();
  std::vector<RobotTrack> all, team[2];
  for(const MatchRobot& r : match.robots)
  {
    const RobotTrack* track = &r.track;
    const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(track, 1), parameters);
    j["robots"].push_back({{"team", r.team}, {"number", r.number}, {"disturbances", r.track.disturbances.size()},
                           {"statistics", s}});
    all.push_back(r.track);
    team[r.team - 1].push_back(r.track);
  }
  j["teams"] = nlohmann::json::array();
  int disturbances = 0;
  for(int t = 1; t <= 2; ++t)
  {
    int n = 0;
    for(const RobotTrack& track : team[t - 1])
      n += static_cast<int>(track.disturbances.size());
    disturbances += n;
    j["teams"].push_back({{"team", t},
                          {"goals", match.score[t - 1]},
                          {"ownGoals", match.ownGoals[t - 1]},
                          {"ownGoalsWhileFlipped", ownGoalsWhileFlipped[t - 1]},
                          {"conceded", match.score[2 - t]},
                          {"disturbances", n},
                          {"statistics", computeStatistics(team[t - 1], parameters)}});
  }
  j["all"] = {{"goals", match.score[0] + match.score[1]},
              {"ownGoals", match.ownGoals[0] + match.ownGoals[1]},
              {"ownGoalsWhileFlipped", ownGoalsWhileFlipped[0] + ownGoalsWhileFlipped[1]},
              {"disturbances", disturbances},
              {"statistics", computeStatistics(all, parameters)}};
  j["events"] = match.events;
  return j;
}

double meanRealTimeFactor(const nlohmann::json& timing)
{
  if(!timing.contains("matches") || timing["matches"].empty())
    return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for(const nlohmann::json& m : timing["matches"])
    sum += m["realTimeFactor"].get<double>();
  return sum / static_cast<double>(timing["matches"].size());
}

nlohmann::json matchTiming(const MatchResult& match)
{
  nlohmann::json modules = nlohmann::json::array();
  for(const Cycle::ModuleTime& t : match.moduleTimes)
    modules.push_back({{"module", t.module},
                       {"millisecondsPerFrame", t.runs > 0 ? 1e3 * t.seconds / static_cast<double>(t.runs) : 0.0}});
  return {{"seed", match.seed},
          {"moduleTimes", modules},
          {"wallTime", match.wallTime},
          {"simulatedTime", match.simulatedTime},
          {"realTimeFactor", match.wallTime > 0.0 ? match.simulatedTime / match.wallTime : 0.0},
          {"robots", match.robots.size()},
          {"frames", match.frames},
          {"cyclesPerSecond", match.wallTime > 0.0 ? static_cast<double>(match.frames) / match.wallTime : 0.0},
          {"cpuTime", match.cpuTime},
          {"realTimeFactorPerCpuSecond", match.cpuTime > 0.0 ? match.simulatedTime / match.cpuTime : 0.0},
          {"threads", match.threads},
          {"robotsWallTime", match.robotsTime},
          {"wallTimeIn",
           {{"rendering", match.renderTime}, {"cycles", match.cycleTime}, {"physicsAndReferee", match.physicsTime}}}};
}

void writeMatchPlots(const MatchResult& match, const StatisticsParameters& parameters, const std::filesystem::path& directory)
{
  std::filesystem::create_directories(directory);
  drawField(match, parameters, directory / "field.png");
  drawTimeline(match, parameters, directory / "timeline.png");
  if(match.snapshot.valid)
    drawCamera(match, directory / "camera.png");
  writeTracks(match, parameters, directory / "tracks.csv");
}

nlohmann::json reportJson(const nlohmann::json& header, const std::vector<nlohmann::json>& matches,
                          const StatisticsParameters& parameters)
{
  nlohmann::json report = header;
  report["definitions"] = statisticsDefinitions(parameters);
  report["statisticsParameters"] = parameters;
  report["matches"] = matches;
  nlohmann::json summary;
  for(const std::string group : {"team1", "team2", "all"})
  {
    nlohmann::json g;
    for(const Headline& h : headlines())
    {
      std::vector<double> values;
      for(const nlohmann::json& m : matches)
      {
        const nlohmann::json& entry = group == "all" ? m["all"] : m["teams"][group == "team1" ? 0 : 1];
        values.push_back(number(entry, h.path));
      }
      g[h.key] = spread(values);
    }
    summary[group] = g;
  }
  report["summary"] = summary;
  return report;
}

std::string summaryTable(const nlohmann::json& report)
{
  const std::vector<std::string> keys = {"correctShare",
                                         "positionErrorMedian",
                                         "orientationErrorMedian",
                                         "compassPeakErrorMedian",
                                         "compassRejectsMirror",
                                         "recoveryRate",
                                         "goals",
                                         "ownGoals",
                                         "ownGoalsWhileFlipped"};
  std::vector<std::string> head = {""};
  for(const std::string& key : keys)
    for(const Headline& h : headlines())
      if(key == h.key)
        head.push_back(h.label);
  std::vector<std::vector<std::string>> rows;
  for(const std::string group : {"team1", "team2", "all"})
  {
    std::vector<std::string> row = {groupName(group)};
    for(const std::string& key : keys)
      for(const Headline& h : headlines())
        if(key == h.key)
          row.push_back(formatSpread(report["summary"][group][key], h.unit));
    rows.push_back(row);
  }
  return alignedTable(head, rows);
}

std::string reportMarkdown(const nlohmann::json& report, const nlohmann::json& timing)
{
  std::ostringstream md;
  const std::size_t matches = report["matches"].size();
  md << "# simmatch: " << report.value("scene", std::string()) << ", scenario " << report.value("scenario", std::string())
     << "\n\n";
  md << matches << " match" << (matches == 1 ? "" : "es") << " of " << report.value("duration", 0.0)
     << " simulated s, seeds " << report["seeds"].dump() << ", " << report.value("playersPerTeam", 0)
     << (report.value("playersPerTeam", 0) == 1 ? " robot" : " robots") << " a team, robot configuration " << report.value("robot", std::string()) << ", location "
     << report.value("location", std::string()) << ".\n\n";

  md << "## Summary (mean ± standard deviation over matches)\n\n";
  std::vector<std::vector<std::string>> rows;
  for(const Headline& h : headlines())
  {
    std::vector<std::string> row = {h.label};
    for(const std::string group : {"team1", "team2", "all"})
      row.push_back(formatSpread(report["summary"][group][h.key], h.unit, true));
    rows.push_back(row);
  }
  md << markdownTable({"", "team 1", "team 2", "all robots"}, rows) << "\n";

  // The issue's targets, judged on the means over the matches.
  {
    const nlohmann::json& all = report["summary"]["all"];
    auto mean = [&](const char* key) { return all[key]["mean"].is_number() ? all[key]["mean"].get<double>() : nan; };
    auto verdict = [](bool known, bool met) { return !known ? std::string("–") : met ? std::string("met") : std::string("missed"); };
    const double correct = mean("correctShare"), ownGoals = mean("ownGoals"), recovery = mean("recoveryRate");
    const double ownGoalsWhileFlipped = mean("ownGoalsWhileFlipped");
    const double rtf = meanRealTimeFactor(timing);
    const int perTeam = report.value("playersPerTeam", 0);
    const double rtfTarget = perTeam <= 1 ? 3.0 : perTeam >= 4 ? 1.0 : nan;
    md << "## Targets (issue 7; all robots, mean over the matches)\n\n";
    std::ostringstream rtfText;
    rtfText << std::fixed << std::setprecision(2) << rtf << "x";
    md << markdownTable(
              {"target", "measured", ""},
              {{"correct playing direction >= 99 % of playing time", format(correct, Headline::share),
                verdict(std::isfinite(correct), correct >= 0.99)},
               {"no own goals", format(ownGoals, Headline::count), verdict(std::isfinite(ownGoals), ownGoals == 0.0)},
               {"(of which by a robot with a flipped estimate)", format(ownGoalsWhileFlipped, Headline::count),
                verdict(std::isfinite(ownGoalsWhileFlipped), ownGoalsWhileFlipped == 0.0)},
               {"recovery to the correct side after >= 99 % of falls and penalties", format(recovery, Headline::share),
                verdict(std::isfinite(recovery), recovery >= 0.99)},
               {perTeam <= 1   ? "real-time factor >= 3x (1 robot a team, upper camera at 30 Hz)"
                : perTeam >= 4 ? "real-time factor >= 1x (4 robots a team, upper camera at 30 Hz)"
                               : "real-time factor (no target for this team size)",
                std::isfinite(rtf) ? rtfText.str() : "–",
                verdict(std::isfinite(rtf) && std::isfinite(rtfTarget), rtf >= rtfTarget)}})
       << "\nThe real-time factor is wall-clock and depends on what else runs on the machine; timing.json also has "
          "simulated seconds per CPU second.\n\n";
  }

  md << "## Matches\n\n";
  for(const nlohmann::json& m : report["matches"])
  {
    md << "### Seed " << m["seed"] << ": " << m["score"][0] << " : " << m["score"][1] << " (own goals "
       << m["ownGoals"][0] << " / " << m["ownGoals"][1] << ")\n\n";
    std::vector<std::vector<std::string>> r;
    auto row = [&](const std::string& name, const nlohmann::json& entry) {
      std::vector<std::string> cells = {name};
      for(const char* key : {"correctShare", "flippedShare", "positionErrorMedian", "positionErrorP95",
                             "orientationErrorMedian", "compassPeakErrorMedian", "compassRejectsMirror", "recoveryRate",
                             "recoveryTimeMedian", "falls", "penalties"})
        for(const Headline& h : headlines())
          if(std::string(key) == h.key)
            cells.push_back(format(number(entry, h.path), h.unit));
      const nlohmann::json& s = entry["statistics"];
      cells.push_back(std::to_string(s["recovered"].get<int>()) + "/" +
                      std::to_string(s["recovered"].get<int>() + s["notRecovered"].get<int>()) + " (+" +
                      std::to_string(s["interrupted"].get<int>()) + ")");
      r.push_back(cells);
    };
    for(const nlohmann::json& t : m["teams"])
      row("team " + std::to_string(t["team"].get<int>()), t);
    for(const nlohmann::json& robot : m["robots"])
      row("  #" + std::to_string(robot["number"].get<int>()) + " (team " + std::to_string(robot["team"].get<int>()) + ")", robot);
    md << markdownTable({"", "correct", "flipped", "pos. median", "pos. p95", "orient. median", "compass median",
                         "compass rejects mirror", "recovered", "recovery median", "falls", "penalties",
                         "recovered/judged (+interrupted)"},
                        r)
       << "\n";
    md << "Events:";
    int shown = 0;
    for(const nlohmann::json& e : m["events"])
    {
      const std::string type = e["type"];
      if(type == "phase" || type == "ballOut")
        continue;
      std::ostringstream when;
      when << std::fixed << std::setprecision(1) << e["time"].get<double>();
      md << (shown++ ? "; " : " ") << when.str() << " s " << type;
      const int team = e["team"].get<int>(), number = e["number"].get<int>();
      if(type == "goal")
      {
        // Whom it counts for and who touched it last: of an own goal, they are different teams.
        // (Match files written before the event had "credited" gave the credited team as "team".)
        const bool own = e["what"].get<std::string>() == "own goal", older = !e.contains("credited");
        const int toucherTeam = older && own ? 3 - team : team;
        const bool deflected = e.value("deflected", false);
        md << " for team " << (older ? team : e["credited"].get<int>()) << " ("
           << (own         ? "own goal, "
               : deflected ? "deflected in, "
                           : "");
        if(number > 0)
        {
          md << "last touched by team " << toucherTeam << " #" << number << ")";
          if(e.contains("touched") && e["touched"].get<double>() >= 0.0)
          {
            std::ostringstream before;
            before << std::fixed << std::setprecision(1) << e["time"].get<double>() - e["touched"].get<double>();
            md << (e["kicked"].get<bool>() ? " kicked " : " by contact ") << before.str() << " s before";
          }
        }
        else
          md << "untouched since the restart)";
        continue;
      }
      if(number > 0)
        md << " team " << team << " #" << number;
      else if(team > 0)
        md << " for team " << team;
      md << " (" << e["what"].get<std::string>() << ")";
    }
    md << (shown ? "" : " none") << ".\n\n";
    const std::string folder = "match-" + std::to_string(m["seed"].get<std::uint32_t>());
    md << "Plots: [field](" << folder << "/field.png), [timeline](" << folder << "/timeline.png), [camera](" << folder
       << "/camera.png); tracks: [" << folder << "/tracks.csv](" << folder << "/tracks.csv).\n\n";
  }

  md << "## Timing (wall clock; not part of report.json, see timing.json)\n\n";
  std::vector<std::vector<std::string>> t;
  for(const nlohmann::json& m : timing["matches"])
  {
    std::ostringstream rtf, wall;
    rtf << std::fixed << std::setprecision(2) << m["realTimeFactor"].get<double>();
    wall << std::fixed << std::setprecision(1) << m["wallTime"].get<double>();
    std::ostringstream cpu, parts;
    cpu << std::fixed << std::setprecision(2) << m.value("realTimeFactorPerCpuSecond", 0.0);
    const nlohmann::json in = m.value("wallTimeIn", nlohmann::json::object());
    parts << std::fixed << std::setprecision(1) << in.value("rendering", 0.0) << " / " << in.value("cycles", 0.0) << " / "
          << in.value("physicsAndReferee", 0.0) << " s";
    t.push_back({std::to_string(m["seed"].get<std::uint32_t>()), std::to_string(m["robots"].get<int>()),
                 std::to_string(m.value("threads", 1)), wall.str() + " s", rtf.str() + "x", cpu.str() + "x",
                 parts.str()});
  }
  md << markdownTable({"seed", "robots", "threads", "wall time", "real-time factor", "simulated s per CPU s",
                       "rendering / cycles / physics"},
                      t)
     << "\nEach frame the physics and the referee run on one thread, then the robots render and run their cycles "
        "side by side on the match's threads. Rendering and cycles are each robot's wall time in the thread that ran "
        "it, summed over the robots: with several threads they add up to more than the wall time of the robots' "
        "part (robotsWallTime in timing.json). Physics is wall time.\n\n";
  // Module times of the first match: they hardly vary between matches of one scenario.
  const nlohmann::json modules = timing["matches"].empty()
                                     ? nlohmann::json::array()
                                     : timing["matches"][0].value("moduleTimes", nlohmann::json::array());
  if(!modules.empty())
  {
    std::vector<std::vector<std::string>> rows;
    double total = 0.0;
    for(const nlohmann::json& m : modules)
    {
      std::ostringstream ms;
      ms << std::fixed << std::setprecision(3) << m["millisecondsPerFrame"].get<double>();
      rows.push_back({m["module"].get<std::string>(), ms.str()});
      total += m["millisecondsPerFrame"].get<double>();
    }
    std::ostringstream ms;
    ms << std::fixed << std::setprecision(3) << total;
    rows.push_back({"all modules", ms.str()});
    md << "A robot's cycle, seed " << timing["matches"][0]["seed"]
       << " (wall time in the robot's thread, in execution order):\n\n"
       << markdownTable({"module", "ms a frame"}, rows) << "\n";
  }
  if(timing.contains("jobs"))
    md << "Matches ran in " << timing["jobs"] << (timing["jobs"] == 1 ? " process" : " parallel processes") << " of "
       << timing.value("threadsPerMatch", 1) << (timing.value("threadsPerMatch", 1) == 1 ? " thread" : " threads")
       << " on " << timing.value("cores", 0) << " cores; "
       << "all of them took " << std::fixed << std::setprecision(1) << timing.value("totalWallTime", 0.0) << " s.\n\n";

  md << "## Definitions\n\n";
  for(const auto& [key, text] : report["definitions"].items())
    md << "- **" << key << "**: " << text.get<std::string>() << "\n";
  md << "\nRules of the matches (scene's `match` section, after the command line): `" << report["matches"][0]["rules"].dump()
     << "`\n";
  return md.str();
}

nlohmann::json comparisonJson(const std::vector<std::string>& scenarios, const std::vector<nlohmann::json>& reports)
{
  nlohmann::json c;
  c["scenarios"] = scenarios;
  c["seeds"] = reports.empty() ? nlohmann::json::array() : reports.front()["seeds"];
  c["scene"] = reports.empty() ? "" : reports.front().value("scene", std::string());
  nlohmann::json table;
  for(const std::string group : {"team1", "team2", "all"})
    for(const Headline& h : headlines())
      for(std::size_t k = 0; k < scenarios.size(); ++k)
        table[group][h.key][scenarios[k]] = reports[k]["summary"][group][h.key];
  c["table"] = table;
  return c;
}

std::string comparisonMarkdown(const nlohmann::json& comparison)
{
  std::ostringstream md;
  const std::vector<std::string> scenarios = comparison["scenarios"];
  md << "# Comparison on " << comparison["scene"].get<std::string>() << ", seeds " << comparison["seeds"].dump()
     << "\n\nMean ± standard deviation [min, max] over the matches; each scenario ran on the same seeds.\n\n";
  for(const std::string group : {"all", "team1", "team2"})
  {
    md << "## " << groupName(group) << "\n\n";
    std::vector<std::string> head = {""};
    head.insert(head.end(), scenarios.begin(), scenarios.end());
    std::vector<std::vector<std::string>> rows;
    for(const Headline& h : headlines())
    {
      std::vector<std::string> row = {h.label};
      for(const std::string& s : scenarios)
        row.push_back(formatSpread(comparison["table"][group][h.key][s], h.unit, true));
      rows.push_back(row);
    }
    md << markdownTable(head, rows) << "\n";
  }
  return md.str();
}

void writeTextFile(const std::filesystem::path& file, const std::string& text)
{
  if(file.has_parent_path())
    std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if(!out)
    throw std::runtime_error(file.string() + ": cannot be written");
}

void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& json) { writeTextFile(file, json.dump(2) + "\n"); }
} // namespace tessera
