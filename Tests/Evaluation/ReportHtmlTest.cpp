// report.html's writer on a tiny synthetic match whose numbers are chosen by hand: two robots,
// four frames, a goal and one camera sample. The embedded JSON must hold what the match and
// the report have, in the viewer's units (mm, mrad, ms, per mille, per cent), in the global
// frame; the page must carry its scripts and need nothing from outside.
#include "Evaluation/ReportHtml.h"
#include "Evaluation/ReportText.h"
#include "Evaluation/ViewerData.h"
#include "Libs/Math/Angle.h"
#include "Libs/Text/Base64.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <iterator>
#include <unistd.h>

namespace tessera
{
namespace
{
RobotFrame frame(double time, const Pose2f& truth, const Pose2f& estimate)
{
  RobotFrame f;
  f.time = time;
  f.truth = truth;
  f.estimate = estimate;
  f.estimateValid = true;
  f.sideConfidence = 0.75f;
  f.ball = Eigen::Vector2f(0.3f, -0.2f);
  return f;
}

/** Team 1 #1 at (1, 0.5) heading 0.1 rad, estimated 0.1 m ahead and 0.1 rad to the left; team 2 #1 at (2, -1) of its
 * own frame and estimated at the mirror image: flipped. Frames at 0, 0.05, 0.1 and 0.2 s. */
MatchResult tinyMatch()
{
  MatchResult m;
  m.scene.name = "Tiny";
  m.scenario = "Compass";
  m.seed = 7;
  m.simulatedTime = 0.25;
  for(int team = 1; team <= 2; ++team)
  {
    MatchRobot r{team, 1, {}};
    for(double t : {0.0, 0.05, 0.1, 0.2})
      r.track.frames.push_back(team == 1 ? frame(t, Pose2f(0.1f, 1.f, 0.5f), Pose2f(0.2f, 1.1f, 0.5f))
                                         : frame(t, Pose2f(0.f, 2.f, -1.f), Pose2f(pi, -2.f, 1.f)));
    m.robots.push_back(r);
  }
  RefereeEvent goal{RefereeEventType::goal, 0.3, 0.3, 0, 1, 1, RefereeDetail::goal, 1};
  m.events = {goal};
  m.score[0] = 1;
  return m;
}

/** A grey 64 x 48 frame of robot 0 at 0.1 s with tile 3 in view, learned, and a density peaked at 10 degrees. */
CameraSnapshot tinySnapshot()
{
  CameraSnapshot s;
  s.valid = true;
  s.robot = 0;
  s.time = 0.1;
  s.image.resize(64, 48);
  std::fill(s.image.yuyv.begin(), s.image.yuyv.end(), 128);
  VisibleTile tile;
  tile.index = 3;
  tile.quad = {Eigen::Vector2f(8.f, 8.f), Eigen::Vector2f(40.f, 8.f), Eigen::Vector2f(40.f, 32.f),
               Eigen::Vector2f(8.f, 32.f)};
  s.tiles.isValid = true;
  s.tiles.tiles = {tile};
  ColourHistogram seen;
  seen[1] = 0.25f;
  seen[5] = 0.75f;
  s.histograms = {true, {seen}};
  s.model.tiles.resize(4);
  s.model.tiles[3].learned = true;
  s.model.tiles[3].histogram[5] = 1.f;
  s.pdf.density.fill(0.f);
  s.pdf.density[10] = 0.5f;
  s.pdf.density[11] = 0.25f;
  s.pdf.density[9] = 0.25f;
  s.pdf.isValid = true;
  s.pdf.peak = degToRad(10.f);
  s.pdf.tilesUsed = 1;
  s.truth = Pose2f(0.1f, 1.f, 0.5f);
  s.estimate = Pose2f(0.2f, 1.1f, 0.5f);
  return s;
}

/** A folder of this test process's own (CTest runs tests side by side), emptied. */
std::filesystem::path scratch(const std::string& name)
{
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tessera-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string fileText(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/** viewer.json of the tiny match with `samples` snapshots, as written and read back. */
nlohmann::json tinyViewerData(int samples = 1)
{
  const std::filesystem::path dir = scratch("viewer-data");
  CameraSamples camera(dir / "samples.jsonl", 32, 90); // half the frame's width
  for(int i = 0; i < samples; ++i)
    camera.add(tinySnapshot());
  writeViewerData(dir / "viewer.json", tinyMatch(), {}, camera);
  const nlohmann::json v = nlohmann::json::parse(fileText(dir / "viewer.json"));
  std::filesystem::remove_all(dir);
  return v;
}

/** The JSON of a page: its data elements' texts joined. */
nlohmann::json embeddedData(const std::string& page, std::size_t* elements = nullptr)
{
  const std::string open = "<script type=\"application/json\" class=\"tessera-data\">";
  std::string text;
  std::size_t count = 0;
  for(std::size_t from = page.find(open); from != std::string::npos; from = page.find(open, from), ++count)
  {
    from += open.size();
    const std::size_t to = page.find("</script>", from);
    text += page.substr(from, to - from);
  }
  if(elements)
    *elements = count;
  return nlohmann::json::parse(text);
}
} // namespace

TEST(ViewerData, TracksEveryTenthOfASecondInTheGlobalFrameInMillimetresAndMilliradians)
{
  const nlohmann::json v = tinyViewerData();
  EXPECT_EQ(v["seed"], 7);
  EXPECT_EQ(v["scene"], "Tiny");
  // The 0.05 s frame falls in the first tenth of a second: left out.
  EXPECT_EQ(v["time"], nlohmann::json({0, 100, 200}));
  EXPECT_EQ(v["ball"]["x"], nlohmann::json({300, 300, 300}));
  EXPECT_EQ(v["ball"]["y"], nlohmann::json({-200, -200, -200}));
  const nlohmann::json& one = v["robots"][0];
  EXPECT_EQ(one["team"], 1);
  EXPECT_EQ(one["x"][0], 1000);
  EXPECT_EQ(one["y"][0], 500);
  EXPECT_EQ(one["heading"][0], 100);
  EXPECT_EQ(one["estimateX"][0], 1100);
  EXPECT_EQ(one["estimateHeading"][0], 200);
  EXPECT_EQ(one["orientationError"][0], 100);
  EXPECT_TRUE(one["compassError"][0].is_null()); // no compass in these frames
  EXPECT_EQ(one["side"][0], 750);
  EXPECT_EQ(one["flags"][0], ViewerFlags::estimateValid | ViewerFlags::playing);
  // Team 2's frame is the global one turned by pi: (2, -1) heading 0 is (-2, 1) heading pi.
  const nlohmann::json& two = v["robots"][1];
  EXPECT_EQ(two["x"][0], -2000);
  EXPECT_EQ(two["y"][0], 1000);
  EXPECT_EQ(two["heading"][0], 3142);
  EXPECT_EQ(two["estimateX"][0], 2000);
  EXPECT_EQ(two["estimateY"][0], -1000);
  EXPECT_EQ(two["orientationError"][0], 3142);
  EXPECT_EQ(two["flags"][0], ViewerFlags::estimateValid | ViewerFlags::flipped | ViewerFlags::playing);
  // The goal with the text report.md gives it.
  ASSERT_EQ(v["events"].size(), 1u);
  EXPECT_EQ(v["events"][0]["type"], "goal");
  EXPECT_EQ(v["events"][0]["text"], "0.3 s goal for team 1 (last touched by team 1 #1)");
}

TEST(ViewerData, CameraSampleHasTheFrameAsJpegTilesHistogramsAndDensity)
{
  const nlohmann::json v = tinyViewerData();
  ASSERT_EQ(v["camera"].size(), 1u);
  const nlohmann::json& s = v["camera"][0];
  EXPECT_EQ(s["robot"], 0);
  EXPECT_EQ(s["time"], 100);
  EXPECT_EQ(s["width"], 32);
  EXPECT_EQ(s["height"], 24);
  EXPECT_EQ(s["cameraWidth"], 64);
  EXPECT_EQ(s["cameraHeight"], 48);
  // The quad in the frame's own pixels, with its tile's index first.
  EXPECT_EQ(s["tiles"], nlohmann::json({{3, 8, 8, 40, 8, 40, 32, 8, 32}}));
  EXPECT_EQ(s["seen"], nlohmann::json({{0, 25, 0, 0, 0, 75, 0, 0, 0, 0, 0, 0, 0, 0}}));
  EXPECT_EQ(s["learned"], nlohmann::json({{0, 0, 0, 0, 0, 100, 0, 0, 0, 0, 0, 0, 0, 0}}));
  EXPECT_EQ(s["pdf"], nlohmann::json({{9, 50}, {10, 100}, {11, 50}})); // the bins that are not 0
  EXPECT_EQ(s["peak"], 175);                                           // 10 degrees
  EXPECT_EQ(s["truth"], 100);
  EXPECT_EQ(s["estimate"], 200);
  // The tile colours as the PNG figures draw them, up to the highest index seen.
  EXPECT_EQ(v["tileColours"].size(), 4u);
  // The JPEG is the grey frame at 32 x 24 (full-range grey 128 stays 128, give or take JPEG).
  const auto jpeg = base64Decode(s["jpeg"].get<std::string>());
  ASSERT_TRUE(jpeg);
  const cv::Mat picture = cv::imdecode(*jpeg, cv::IMREAD_COLOR);
  ASSERT_EQ(picture.cols, 32);
  ASSERT_EQ(picture.rows, 24);
  EXPECT_NEAR(picture.at<cv::Vec3b>(12, 16)[1], 128, 3);
}

TEST(ViewerData, StreamedFileIsTheWholeObjectsDump)
{
  // Three samples spooled to a file and spliced into viewer.json: the same bytes as the object
  // with the samples in memory, dumped whole.
  const std::filesystem::path dir = scratch("viewer-stream");
  CameraSamples camera(dir / "samples.jsonl", 32, 90);
  CameraSnapshot second = tinySnapshot();
  second.time = 1.1;
  second.tiles.tiles[0].index = 6;
  for(const CameraSnapshot& s : {tinySnapshot(), second, tinySnapshot()})
    camera.add(s);
  writeViewerData(dir / "viewer.json", tinyMatch(), {}, camera);

  nlohmann::json whole = viewerData(tinyMatch(), {}, 7);
  std::ifstream spool(dir / "samples.jsonl");
  for(std::string line; std::getline(spool, line);)
    whole["camera"].push_back(nlohmann::json::parse(line));
  ASSERT_EQ(whole["camera"].size(), 3u);
  EXPECT_EQ(whole["camera"][1]["time"], 1100);
  EXPECT_EQ(camera.tileCount(), 7); // tile 6 is the highest
  EXPECT_EQ(fileText(dir / "viewer.json"), whole.dump());
  EXPECT_EQ(whole["tileColours"].size(), 7u);
  std::filesystem::remove_all(dir);
}

TEST(ViewerData, NoSamplesGiveAnEmptyCameraAndNoTileColours)
{
  const nlohmann::json v = tinyViewerData(0);
  EXPECT_EQ(v["camera"], nlohmann::json::array());
  EXPECT_EQ(v["tileColours"], nlohmann::json::array());
}

TEST(ViewerData, SpoolThatCannotBeWrittenIsAnErrorNamingIt)
{
  try
  {
    CameraSamples camera("/nonexistent-tessera-folder/samples.jsonl");
    FAIL() << "no error";
  }
  catch(const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-tessera-folder/samples.jsonl"), std::string::npos) << e.what();
  }
}

TEST(ReportHtml, PageEmbedsTheReportTablesAndMatchesAndNeedsNothingFromOutside)
{
  const MatchResult match = tinyMatch();
  ReportHeader header;
  header.scene = "Tiny";
  header.scenario = "Compass";
  header.seeds = {7};
  const Report report = makeReport(header, {matchOutcome(match, {})}, {});
  const nlohmann::json viewer = tinyViewerData();
  const std::string page = viewerPage(reportPageData(report, {"Compass", {viewer}, {"match-8"}}));

  const nlohmann::json data = embeddedData(page);
  EXPECT_EQ(data["title"], "simmatch: Tiny, scenario Compass");
  EXPECT_EQ(data["binColours"].size(), 14u);
  EXPECT_EQ(data["binColours"][1], "#f5f5f5"); // the white bin
  ASSERT_EQ(data["scenarios"].size(), 1u);
  EXPECT_EQ(data["scenarios"][0]["matches"][0], viewer);
  EXPECT_EQ(data["scenarios"][0]["missing"], nlohmann::json({"match-8"}));
  EXPECT_EQ(data["report"].dump(), nlohmann::json(report).dump()); // as dumped: NaN is null
  // report.md's tables as text: the summary, then the match's.
  ASSERT_EQ(data["tables"].size(), 2u);
  EXPECT_EQ(data["tables"][0]["head"], nlohmann::json(headlineTable(report).head));
  EXPECT_EQ(data["tables"][0]["rows"], nlohmann::json(headlineTable(report).rows));
  EXPECT_EQ(data["tables"][1]["title"], "Seed 7: 1 : 0 (own goals 0 / 0)");
  // Team 1 always right, team 2 always flipped.
  EXPECT_EQ(data["tables"][1]["rows"][0][1], "100.0 %");
  EXPECT_EQ(data["tables"][1]["rows"][1][2], "100.0 %");

  // Self-contained: styles and scripts inline (uPlot among them), nothing loaded by address.
  for(const char* part : {"var uPlot", "class FieldView", "class CameraView", "class Timeline", "class Viewer"})
    EXPECT_NE(page.find(part), std::string::npos) << part;
  for(const char* outside : {"<script src", "<link", "@import", "url(http"})
    EXPECT_EQ(page.find(outside), std::string::npos) << outside;
  EXPECT_EQ(page.find("<!-- tessera:"), std::string::npos); // every marker replaced
}

TEST(ReportHtml, LargeDataIsCutIntoElementsBetweenCharacters)
{
  // 100 000 two-byte characters: 200 kB of UTF-8, cut into elements of 64 kB that join to the document again.
  std::string degrees;
  for(int i = 0; i < 100000; ++i)
    degrees += "°";
  std::size_t elements = 0;
  EXPECT_EQ(embeddedData(viewerPage({{"text", degrees}}), &elements)["text"], degrees);
  EXPECT_EQ(elements, 4u);
}

TEST(ReportHtml, JsonCannotEndItsScriptElement)
{
  const std::string page = viewerPage({{"title", "</script><script>alert(1)</script>"}});
  EXPECT_EQ(embeddedData(page)["title"], "</script><script>alert(1)</script>");
  EXPECT_NE(page.find("\\u003c/script>\\u003cscript>"), std::string::npos);
}

TEST(ReportHtml, ReportAndComparisonFilesReadTheMatchFolders)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tessera-report-html";
  std::filesystem::remove_all(dir);
  const nlohmann::json viewer = tinyViewerData();
  for(const char* scenario : {"A", "B"})
    writeTextFile(dir / scenario / "match-7" / "viewer.json", viewer.dump());
  ReportHeader header;
  header.scenario = "A";
  header.seeds = {7, 8}; // match-8 has no viewer data
  const Report report = makeReport(header, {matchOutcome(tinyMatch(), {})}, {});
  writeReportHtml(report, dir / "A");
  std::ifstream in(dir / "A" / "report.html");
  const nlohmann::json data = embeddedData(std::string(std::istreambuf_iterator<char>(in), {}));
  EXPECT_EQ(data["scenarios"][0]["matches"], nlohmann::json::array({viewer}));
  EXPECT_EQ(data["scenarios"][0]["missing"], nlohmann::json({"match-8"}));

  writeComparisonHtml(makeComparison({"A", "B"}, {report, report}), dir);
  std::ifstream compared(dir / "compare.html");
  const nlohmann::json comparison = embeddedData(std::string(std::istreambuf_iterator<char>(compared), {}));
  ASSERT_EQ(comparison["scenarios"].size(), 2u);
  EXPECT_EQ(comparison["scenarios"][1]["name"], "B");
  EXPECT_EQ(comparison["scenarios"][1]["matches"][0]["seed"], 7);
  EXPECT_EQ(comparison["tables"].size(), 3u); // all robots, team 1, team 2
  EXPECT_EQ(comparison["tables"][0]["head"], nlohmann::json({"", "A", "B"}));
  std::filesystem::remove_all(dir);
}
} // namespace tessera
