// A match gives the same results on one thread and on two: Workshop2012 (a cylinder backdrop,
// open at the top), two robots a team at 320 x 240 with the compass scenario, so that what
// each robot estimates follows from its images bit for bit; frequent stumbles and penalties.
// Every frame of every track is compared exactly, with the events, the score, the report and
// the camera figure's image.
#include "Evaluation/MatchReport.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
MatchResult play(int threads)
{
  MatchSetup setup;
  setup.scene = TESSERA_SOURCE_DIR "/Scenes/Workshop2012.json";
  setup.configRoot = TESSERA_SOURCE_DIR "/Config";
  setup.robot = "Regression";
  setup.scenario = "Compass";
  setup.seed = 5;
  setup.playersPerTeam = 2;
  setup.threads = threads;
  setup.snapshotTime = 6.0;
  MatchRules rules;
  rules.duration = 12.f;
  rules.initialTime = 0.5f;
  rules.readyTime = 2.f; // then the referee places them: PLAYING from 3 s on
  rules.setTime = 0.5f;
  rules.randomFallRate = 40.f;
  rules.penalties.illegalRate = 10.f;
  rules.penalties.removalTime = 2.f;
  setup.rules = rules;
  return runMatch(setup);
}

void expectSameFrame(const RobotFrame& a, const RobotFrame& b, const std::string& where)
{
  EXPECT_EQ(a.time, b.time) << where;
  EXPECT_EQ(a.phase, b.phase) << where;
  EXPECT_EQ(a.penalized, b.penalized) << where;
  EXPECT_EQ(a.upright, b.upright) << where;
  for(const auto& [x, y] : {std::pair{a.truth, b.truth}, std::pair{a.estimate, b.estimate}})
  {
    EXPECT_EQ(x.translation.x(), y.translation.x()) << where;
    EXPECT_EQ(x.translation.y(), y.translation.y()) << where;
    EXPECT_EQ(x.rotation, y.rotation) << where;
  }
  EXPECT_EQ(a.estimateValid, b.estimateValid) << where;
  EXPECT_EQ(a.sideConfidence, b.sideConfidence) << where;
  EXPECT_EQ(a.compassValid, b.compassValid) << where;
  EXPECT_EQ(a.compassTiles, b.compassTiles) << where;
  EXPECT_EQ(a.compassPeak, b.compassPeak) << where;
  EXPECT_EQ(a.compassTrueMass, b.compassTrueMass) << where;
  EXPECT_EQ(a.ball, b.ball) << where;
}
} // namespace

TEST(MatchThreads, OneThreadAndTwoGiveTheSameMatchFrameByFrame)
{
  const MatchResult one = play(1), two = play(2);
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);

  ASSERT_EQ(one.robots.size(), 4u);
  ASSERT_EQ(two.robots.size(), 4u);
  for(std::size_t r = 0; r < one.robots.size(); ++r)
  {
    const std::vector<RobotFrame>&a = one.robots[r].track.frames, &b = two.robots[r].track.frames;
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 250u);
    for(std::size_t i = 0; i < a.size(); ++i)
    {
      expectSameFrame(a[i], b[i], "robot " + std::to_string(r) + ", frame " + std::to_string(i));
      if(testing::Test::HasFailure())
        return;
    }
  }
  EXPECT_EQ(nlohmann::json(one.events).dump(), nlohmann::json(two.events).dump());
  EXPECT_EQ(one.score[0], two.score[0]);
  EXPECT_EQ(one.score[1], two.score[1]);
  const StatisticsParameters p;
  EXPECT_EQ(nlohmann::json(makeReport({}, {matchOutcome(one, p)}, p)).dump(),
            nlohmann::json(makeReport({}, {matchOutcome(two, p)}, p)).dump());
  ASSERT_TRUE(one.snapshot.valid);
  ASSERT_TRUE(two.snapshot.valid);
  EXPECT_EQ(one.snapshot.time, two.snapshot.time);
  EXPECT_TRUE(one.snapshot.image.yuyv == two.snapshot.image.yuyv);

  // The match is one in which robots fall and are penalized, and the compass is at work.
  int falls = 0, penalties = 0, compassFrames = 0;
  for(const RefereeEvent& e : one.events)
  {
    falls += e.type == RefereeEventType::fall ? 1 : 0;
    penalties += e.type == RefereeEventType::penalty ? 1 : 0;
  }
  for(const MatchRobot& r : one.robots)
    for(const RobotFrame& f : r.track.frames)
      compassFrames += f.compassValid ? 1 : 0;
  EXPECT_GT(falls, 0);
  EXPECT_GT(penalties, 0);
  EXPECT_GT(compassFrames, 500);

  // Both ran the same frames and modules; the times are each robot's in its thread.
  EXPECT_EQ(one.frames, two.frames);
  ASSERT_EQ(one.moduleTimes.size(), two.moduleTimes.size());
  for(std::size_t m = 0; m < one.moduleTimes.size(); ++m)
    EXPECT_EQ(one.moduleTimes[m].runs, two.moduleTimes[m].runs);
  EXPECT_GT(two.robotsTime, 0.0);
  EXPECT_LE(two.robotsTime, two.wallTime);
}
} // namespace tessera
