// Match statistics on synthetic trajectories whose answers are known by construction:
// flipped for exactly a quarter of the playing time, errors of known sizes, recoveries of
// known lengths, compass frames with known peaks and masses; per kind of disturbance: a mirror
// kidnap recovered after exactly 3.0 s, a wrong flip with no event to explain it and a flip that
// a kidnap explains; and that a match without ambiguity events writes none of it.
#include "Evaluation/MatchStatistics.h"
#include "Evaluation/AmbiguityStatistics.h"
#include "Evaluation/MatchOutcome.h"

#include "Libs/Math/Angle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tessera
{
namespace
{
constexpr double frameTime = 0.1; // 10 Hz: times are k / 10 exactly enough for 1e-9 comparisons

/** `seconds` of PLAYING at 10 Hz, standing at `truth`, estimated there. */
RobotTrack still(double seconds, const Pose2f& truth = Pose2f(0.3f, -1.f, 0.5f))
{
  RobotTrack track;
  const int n = static_cast<int>(std::lround(seconds / frameTime));
  for(int k = 0; k < n; ++k)
  {
    RobotFrame f;
    f.time = k * frameTime;
    f.truth = truth;
    f.estimate = truth;
    f.estimateValid = true;
    f.sideConfidence = 0.9f;
    track.frames.push_back(f);
  }
  return track;
}

void flip(RobotTrack& track, double from, double to)
{
  for(RobotFrame& f : track.frames)
    if(f.time >= from - 1e-9 && f.time < to - 1e-9)
      f.estimate = f.truth.mirrored();
}

const KindRecovery& kind(const AmbiguityStatistics& a, DisturbanceType type)
{
  return a.kinds.at(static_cast<std::size_t>(type));
}
} // namespace

TEST(MatchStatistics, QuantilesInterpolateBetweenOrderStatistics)
{
  std::vector<double> v;
  for(int i = 100; i >= 1; --i)
    v.push_back(i);
  // Position (n - 1) q: the median of 1..100 lies half-way between 50 and 51; p95 at 94.05 -> 95.05.
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 50.5);
  EXPECT_NEAR(quantile(v, 0.95), 95.05, 1e-9);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  const Quantiles q = quantiles({1.0, 2.0, 6.0});
  EXPECT_EQ(q.count, 3);
  EXPECT_DOUBLE_EQ(q.median, 2.0);
  EXPECT_DOUBLE_EQ(q.mean, 3.0);
  EXPECT_NEAR(q.p95, 2.0 + 0.9 * 4.0, 1e-12); // position 1.9
}

TEST(MatchStatistics, FlippedMeansCloserToTheMirrorImage)
{
  const Pose2f truth(0.f, 1.f, 0.f);
  EXPECT_FALSE(isFlipped(truth, truth, 1.f));
  EXPECT_TRUE(isFlipped(truth.mirrored(), truth, 1.f));
  // Right place, heading wrong by pi: d to truth = pi m, to the mirror (-1, 0, pi) = 2 m -> flipped.
  EXPECT_TRUE(isFlipped(Pose2f(pi, 1.f, 0.f), truth, 1.f));
  // The same 3 m from the centre: d to the mirror = 6 m > pi -> not flipped.
  EXPECT_FALSE(isFlipped(Pose2f(pi, 3.f, 0.f), Pose2f(0.f, 3.f, 0.f), 1.f));
  // Near the centre only the heading decides: facing the other way is flipped.
  EXPECT_TRUE(isFlipped(Pose2f(3.f, 0.05f, 0.f), Pose2f(0.f, 0.f, 0.f), 1.f));
  EXPECT_NEAR(poseDistance(Pose2f(0.5f, 0.f, 0.f), Pose2f(0.f, 3.f, 4.f), 2.f), std::sqrt(25.f + 1.f), 1e-5f);
}

TEST(MatchStatistics, FlippedForAQuarterOfThePlayingTime)
{
  RobotTrack track = still(100.0);
  flip(track, 25.0, 50.0);
  // Not playing (READY) and penalized frames do not count, whatever they show.
  for(RobotFrame& f : track.frames)
  {
    if(f.time >= 80.0 - 1e-9 && f.time < 90.0 - 1e-9)
      f.phase = GamePhase::ready, f.estimate = f.truth.mirrored();
    if(f.time >= 90.0 - 1e-9)
      f.penalized = true, f.estimate = f.truth.mirrored();
  }
  // Playing: 0..80 s, flipped 25..50 s -> 25 / 80.
  const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&track, 1), {});
  EXPECT_NEAR(s.playingTime, 80.0, 1e-9);
  EXPECT_NEAR(s.flippedShare, 25.0 / 80.0, 1e-9);
  EXPECT_NEAR(s.correctShare, 55.0 / 80.0, 1e-9);
  EXPECT_NEAR(s.unknownShare, 0.0, 1e-12);

  // Exactly 25 % flipped over the whole of a plain track, and 10 % without an estimate.
  RobotTrack plain = still(40.0);
  flip(plain, 10.0, 20.0);
  for(RobotFrame& f : plain.frames)
    if(f.time >= 30.0 - 1e-9 && f.time < 34.0 - 1e-9)
      f.estimateValid = false;
  const DirectionStatistics q = computeStatistics(std::span<const RobotTrack>(&plain, 1), {});
  EXPECT_NEAR(q.flippedShare, 0.25, 1e-9);
  EXPECT_NEAR(q.unknownShare, 0.10, 1e-9);
  EXPECT_NEAR(q.correctShare, 0.65, 1e-9);
}

TEST(MatchStatistics, TeamsPoolTheirRobotsTime)
{
  RobotTrack a = still(30.0), b = still(10.0);
  flip(b, 0.0, 10.0);
  const std::vector<RobotTrack> team = {a, b};
  const DirectionStatistics s = computeStatistics(team, {});
  EXPECT_NEAR(s.playingTime, 40.0, 1e-9);
  EXPECT_NEAR(s.flippedShare, 0.25, 1e-9);
}

TEST(MatchStatistics, ErrorsOverNotFlippedFramesOnly)
{
  // 100 frames: position error k cm and orientation error k mrad in frame k (k = 1..100),
  // plus 20 flipped frames that must not count.
  RobotTrack track = still(12.0, Pose2f(0.f, -2.f, 0.f));
  for(std::size_t k = 0; k < track.frames.size(); ++k)
  {
    RobotFrame& f = track.frames[k];
    if(k < 100)
      f.estimate = Pose2f(0.001f * static_cast<float>(k + 1), -2.f + 0.01f * static_cast<float>(k + 1), 0.f);
    else
      f.estimate = f.truth.mirrored();
  }
  const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&track, 1), {});
  EXPECT_EQ(s.positionError.count, 100);
  EXPECT_NEAR(s.positionError.median, 0.505, 1e-5);
  EXPECT_NEAR(s.positionError.p95, 0.9505, 1e-5);
  EXPECT_NEAR(s.orientationError.median, 0.0505, 1e-6);
  EXPECT_NEAR(s.orientationError.p95, 0.09505, 1e-6);
  EXPECT_NEAR(s.flippedShare, 20.0 / 120.0, 1e-9);
}

TEST(MatchStatistics, CompassJudgedOnFramesWithEnoughTiles)
{
  RobotTrack track = still(10.0, Pose2f(1.f, 0.f, 0.f)); // 100 frames, true heading 1 rad
  for(std::size_t k = 0; k < track.frames.size(); ++k)
  {
    RobotFrame& f = track.frames[k];
    f.compassValid = k < 90;
    f.compassTiles = k < 80 ? 6 : 2; // 80 frames count with the default minimum of 4
    f.compassPeak = 1.f + (k % 2 == 0 ? 0.1f : -0.2f);
    f.compassTrueMass = k < 60 ? 0.8f : 0.3f; // rejects the mirror in 60 of the 80
  }
  const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&track, 1), {});
  EXPECT_EQ(s.compassFrames, 80);
  EXPECT_NEAR(s.compassFrameShare, 0.8, 1e-12);
  EXPECT_NEAR(s.compassRejectsMirror, 0.75, 1e-12);
  EXPECT_NEAR(s.compassPeakError.median, 0.15, 1e-6); // half 0.1, half 0.2
  EXPECT_NEAR(s.compassPeakError.p95, 0.2, 1e-6);
}

TEST(MatchStatistics, MassNearAnOrientationCountsHalfADensity)
{
  std::vector<float> flat(360, 1.f / 360.f);
  EXPECT_NEAR(massNear(flat, 0.3f), 0.5f, 1e-4f);
  std::vector<float> spike(360, 0.f);
  spike[10] = 1.f; // at 10 degrees
  EXPECT_NEAR(massNear(spike, degToRad(10.f)), 1.f, 1e-6f);
  EXPECT_NEAR(massNear(spike, degToRad(10.f + 180.f)), 0.f, 1e-6f);
  EXPECT_NEAR(massNear(spike, degToRad(10.f - 89.f)), 1.f, 1e-6f);
  EXPECT_NEAR(massNear(spike, degToRad(10.f - 91.f)), 0.f, 1e-6f);
  EXPECT_NEAR(massNear(spike, degToRad(10.f - 90.f)), 0.5f, 1e-4f); // the bin straddles the edge
}

TEST(MatchStatistics, RecoveryAfterFallsPenaltiesAndPlacements)
{
  StatisticsParameters p;
  p.recoveryHold = 2.f;
  p.maxRecoveryTime = 10.f;
  RobotTrack track = still(120.0);
  // 1. A fall 10..12 s; flipped from 10 to 15 s: recovered 3 s after it was up again.
  flip(track, 10.0, 15.0);
  track.disturbances.push_back({DisturbanceType::fall, 10.0, 12.0});
  // 2. A penalty 30..40 s (penalized frames), correct right on return: recovery time 0.
  for(RobotFrame& f : track.frames)
    if(f.time >= 30.0 - 1e-9 && f.time < 40.0 - 1e-9)
      f.penalized = true;
  track.disturbances.push_back({DisturbanceType::penalty, 30.0, 40.0});
  // 3. A placement at 50 s, flipped from then on until 70 s: not within 10 s -> not recovered.
  flip(track, 50.0, 70.0);
  track.disturbances.push_back({DisturbanceType::placement, 50.0, 50.0});
  // 4. A fall 75..76 s with a flip until 78.5 s, and the next fall at 79 s: only 0.5 s of
  //    correct direction before it -> interrupted, correct at its end.
  flip(track, 75.0, 78.5);
  track.disturbances.push_back({DisturbanceType::fall, 75.0, 76.0});
  // 5. That fall 79..80 s with a flip until 81 s and a break (no estimate) at 82 s: the
  //    stretch 81..82 is too short; from 82.1 s on it holds -> recovered after 2.1 s.
  flip(track, 79.0, 81.0);
  for(RobotFrame& f : track.frames)
    if(std::abs(f.time - 82.0) < 1e-6)
      f.estimateValid = false;
  track.disturbances.push_back({DisturbanceType::fall, 79.0, 80.0});

  const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&track, 1), p);
  ASSERT_EQ(s.recoveries.size(), 5u);
  EXPECT_EQ(s.recoveries[0].outcome, Recovery::recovered);
  EXPECT_NEAR(s.recoveries[0].recoveryTime, 3.0, 1e-9);
  EXPECT_FALSE(s.recoveries[0].flippedBefore);
  EXPECT_EQ(s.recoveries[1].outcome, Recovery::recovered);
  EXPECT_NEAR(s.recoveries[1].recoveryTime, 0.0, 1e-9);
  EXPECT_EQ(s.recoveries[2].outcome, Recovery::notRecovered);
  EXPECT_TRUE(s.recoveries[2].flippedAtEnd);
  EXPECT_EQ(s.recoveries[3].outcome, Recovery::interrupted);
  EXPECT_FALSE(s.recoveries[3].flippedAtEnd);
  EXPECT_EQ(s.recoveries[4].outcome, Recovery::recovered);
  EXPECT_NEAR(s.recoveries[4].recoveryTime, 2.1, 1e-9);
  EXPECT_FALSE(s.recoveries[4].flippedBefore); // correct again at 78.9 s
  EXPECT_EQ(s.falls, 3);
  EXPECT_EQ(s.penalties, 1);
  EXPECT_EQ(s.placements, 1);
  EXPECT_EQ(s.recovered, 3);
  EXPECT_EQ(s.notRecovered, 1);
  EXPECT_EQ(s.interrupted, 1);
  EXPECT_NEAR(s.recoveryRate, 0.75, 1e-12);
  EXPECT_NEAR(s.recoveryTime.median, 2.1, 1e-9);
}

TEST(MatchStatistics, AnEventAtTheEndOfTheMatchIsInterrupted)
{
  StatisticsParameters p;
  RobotTrack track = still(20.0);
  flip(track, 15.0, 20.0);
  track.disturbances.push_back({DisturbanceType::fall, 15.0, 18.0});
  track.disturbances.push_back({DisturbanceType::penalty, 19.0, -1.0}); // never over
  const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&track, 1), p);
  EXPECT_EQ(s.interrupted, 2);
  EXPECT_TRUE(std::isnan(s.recoveryRate));
  const nlohmann::json j = s;
  EXPECT_EQ(j["recoveryRate"].dump(), "null"); // NaN is written as null
}
} // namespace tessera

namespace tessera
{
TEST(MatchStatistics, FlippedAtLooksAtTheLastFrameBefore)
{
  RobotTrack track = still(100.0);
  flip(track, 25.0, 50.0);
  EXPECT_FALSE(flippedAt(track, -1.0, 1.f)); // before the first frame
  EXPECT_FALSE(flippedAt(track, 24.95, 1.f));
  EXPECT_TRUE(flippedAt(track, 25.0, 1.f));
  EXPECT_TRUE(flippedAt(track, 49.95, 1.f));
  EXPECT_FALSE(flippedAt(track, 50.05, 1.f));
  track.frames[300].estimateValid = false; // t = 30: no estimate, so no belief in the wrong direction
  EXPECT_FALSE(flippedAt(track, 30.05, 1.f));
}

TEST(MatchStatistics, OwnGoalsWhileFlippedAreThoseOfARobotWithAFlippedEstimate)
{
  MatchResult match;
  match.robots = {{1, 1, still(100.0)}, {2, 1, still(100.0)}};
  flip(match.robots[0].track, 25.0, 50.0);
  flip(match.robots[1].track, 70.0, 80.0);
  // As the referee writes them: the toucher by its own team and number, the team credited apart.
  auto goal = [&](double time, int toucher, int credited, bool deflected = false)
  {
    const int team = toucher >= 0 ? match.robots[static_cast<std::size_t>(toucher)].team : 0;
    const bool own = toucher >= 0 && team != credited && !deflected;
    const RefereeDetail what = own ? RefereeDetail::ownGoal : RefereeDetail::goal;
    RefereeEvent e{RefereeEventType::goal, time, time, toucher, team, toucher >= 0 ? 1 : 0, what, credited};
    e.deflected = deflected;
    return e;
  };
  match.events = {goal(30.0, 0, 2),       // team 1's robot, flipped: own goal while flipped
                  goal(32.0, 0, 2, true), // flipped, but it deflected a shot on target: the attackers' goal
                  goal(60.0, 0, 2),       // the same robot, not flipped: an own goal, not while flipped
                  goal(75.0, 1, 1),       // team 2's robot, flipped: own goal while flipped
                  goal(78.0, 1, 2),       // flipped, yet a goal on the opponent's goal: no own goal
                  goal(90.0, -1, 1)};     // nobody touched it
  match.ownGoals[0] = 2;
  match.ownGoals[1] = 1;
  const MatchOutcome o = matchOutcome(match, StatisticsParameters{});
  EXPECT_EQ(o.teams[0].ownGoalsWhileFlipped, 1);
  EXPECT_EQ(o.teams[1].ownGoalsWhileFlipped, 1);
  EXPECT_EQ(o.all.ownGoalsWhileFlipped, 2);
  EXPECT_EQ(o.all.ownGoals, 3);
}

TEST(AmbiguityStatistics, AKidnapRecoveredAfterExactlyThreeSeconds)
{
  // Kidnapped at 10 s: the estimate stays where it was, which is now the mirror image of the
  // truth, until 13.0 s; then correct to the end (recoveryHold 2 s is met at 15 s).
  RobotTrack track = still(40.0);
  flip(track, 10.0, 13.0);
  track.disturbances.push_back({DisturbanceType::mirrorKidnap, 10.0, 10.0});
  const StatisticsParameters p;
  const DirectionStatistics s = computeStatistics(std::span<const RobotTrack>(&track, 1), p);
  const AmbiguityStatistics a = ambiguityStatistics(std::span<const RobotTrack>(&track, 1), s, p);
  ASSERT_EQ(a.kinds.size(), disturbanceTypes().size());
  const KindRecovery& k = kind(a, DisturbanceType::mirrorKidnap);
  EXPECT_EQ(k.events, 1);
  EXPECT_EQ(k.judged, (std::array<int, 3>{1, 1, 1}));
  // Watched from its end (10 s) to the end of the last frame (39.9 + 0.1 s).
  EXPECT_NEAR(watchedTimes(std::span<const RobotTrack>(&track, 1)).at(0), 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.within5, 1.0);
  EXPECT_DOUBLE_EQ(k.within10, 1.0);
  EXPECT_DOUBLE_EQ(k.within30, 1.0);
  EXPECT_NEAR(k.timeMedian, 3.0, 1e-9);
  EXPECT_NEAR(k.timeP90, 3.0, 1e-9);
  // Flipped 3 of 40 s; a kidnap explains the flip: no wrong flip.
  EXPECT_NEAR(a.flippedShare, 3.0 / 40.0, 1e-9);
  EXPECT_EQ(a.wrongFlips, 0);
  EXPECT_EQ(kind(a, DisturbanceType::restart).events, 0);
  EXPECT_TRUE(std::isnan(kind(a, DisturbanceType::restart).within5));
}

TEST(AmbiguityStatistics, WithinALimitCountsARecoveryOfExactlyThatLength)
{
  std::vector<RecoveryOutcome> r(4);
  for(RecoveryOutcome& o : r)
    o.type = DisturbanceType::turnedGetUp;
  r[0].outcome = Recovery::recovered, r[0].recoveryTime = 3.0;
  r[1].outcome = Recovery::recovered, r[1].recoveryTime = 5.0; // at the limit: within 5 s
  r[2].outcome = Recovery::recovered, r[2].recoveryTime = 12.0;
  r[3].outcome = Recovery::notRecovered;
  const std::vector<double> watched = {40.0, 40.0, 40.0, 40.0};
  const StatisticsParameters p; // recoveryHold 2 s
  const KindRecovery k = kindRecovery(r, watched, DisturbanceType::turnedGetUp, p);
  EXPECT_EQ(k.events, 4);
  EXPECT_EQ(k.judged, (std::array<int, 3>{4, 4, 4}));
  EXPECT_EQ(k.recovered, (std::array<int, 3>{2, 2, 3}));
  EXPECT_DOUBLE_EQ(k.within5, 0.5);
  EXPECT_DOUBLE_EQ(k.within10, 0.5);
  EXPECT_DOUBLE_EQ(k.within30, 0.75);
  EXPECT_DOUBLE_EQ(k.timeMedian, 5.0);
  EXPECT_NEAR(k.timeP90, 5.0 + 0.8 * 7.0, 1e-12); // position 0.9 * 2 = 1.8 between 5 and 12
  // Not recovered, interrupted 8 s after its end: known not to have recovered within 5 s (8 >= 5 + 2),
  // not known for 10 s.
  r[3].outcome = Recovery::interrupted;
  const std::vector<double> interrupted = {40.0, 40.0, 40.0, 8.0};
  const KindRecovery cut = kindRecovery(r, interrupted, DisturbanceType::turnedGetUp, p);
  EXPECT_EQ(cut.judged, (std::array<int, 3>{4, 3, 3}));
  EXPECT_DOUBLE_EQ(cut.within5, 0.5);
  EXPECT_DOUBLE_EQ(cut.within10, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(cut.within30, 1.0);
  EXPECT_EQ(kindRecovery(r, watched, DisturbanceType::fall, p).events, 0);
  // Two matches' figures pooled: counts summed, times of all recovered events.
  const std::vector<KindRecovery> both = {k, cut};
  std::vector<RecoveryOutcome> all = r;
  all.insert(all.end(), r.begin(), r.end());
  const KindRecovery pooled = pooledRecovery(both, all);
  EXPECT_EQ(pooled.events, 8);
  EXPECT_EQ(pooled.judged, (std::array<int, 3>{8, 7, 7}));
  EXPECT_DOUBLE_EQ(pooled.within10, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(pooled.timeMedian, 5.0);
}

TEST(AmbiguityStatistics, AFlipNoEventExplainsIsAWrongFlip)
{
  // Correct for 10 s, then flipped from 10 s to 20 s with nothing happening: one wrong flip.
  RobotTrack track = still(30.0);
  flip(track, 10.0, 20.0);
  const StatisticsParameters p;
  EXPECT_EQ(wrongFlips(track, p), 1);
  // A fall from 9 to 9.5 s (within the correct stretch before the flip) explains it.
  RobotTrack fell = track;
  fell.disturbances.push_back({DisturbanceType::fall, 9.0, 9.5});
  EXPECT_EQ(wrongFlips(fell, p), 0);
  // A disturbance before the correct stretch began does not.
  RobotTrack earlier = track;
  earlier.disturbances.push_back({DisturbanceType::fall, 0.0, 0.4});
  EXPECT_EQ(wrongFlips(earlier, p), 0);    // the stretch starts at 0 s, while the fall ran
  earlier.frames[5].estimateValid = false; // now it starts at 0.6 s, after the fall
  EXPECT_EQ(wrongFlips(earlier, p), 1);
  // Correct for less than recoveryHold before the flip: no wrong flip (it had not been right).
  RobotTrack brief = still(30.0);
  flip(brief, 0.0, 9.0);
  flip(brief, 10.0, 20.0); // correct only from 9 to 10 s
  EXPECT_EQ(wrongFlips(brief, p), 0);
}

TEST(AmbiguityStatistics, TheLongestFlippedStretchIsTheLongestRunOfFlippedFramesInGame)
{
  // Flipped from 10 to 13 s and from 15 to 20 s: the longest stretch is 5 s.
  RobotTrack track = still(30.0);
  flip(track, 10.0, 13.0);
  flip(track, 15.0, 20.0);
  const StatisticsParameters p;
  EXPECT_NEAR(longestFlipped(track, p), 5.0, 1e-9);
  // A penalized frame at 17 s cuts the second into 2 s and 3 s less a frame: the first, 3 s, is longest.
  RobotTrack cut = track;
  for(RobotFrame& f : cut.frames)
    f.penalized = std::abs(f.time - 17.0) < 1e-9;
  EXPECT_NEAR(longestFlipped(cut, p), 3.0, 1e-9);
  // Of two robots, the longest of either; none flipped: 0.
  const std::vector<RobotTrack> both = {cut, track};
  const AmbiguityStatistics a = ambiguityStatistics(both, computeStatistics(both, p), p);
  EXPECT_NEAR(a.longestFlipped, 5.0, 1e-9);
  EXPECT_EQ(longestFlipped(still(30.0), p), 0.0);
}

TEST(AmbiguityStatistics, AMatchWithoutAmbiguityEventsWritesNoneOfIt)
{
  MatchOutcome o;
  nlohmann::json j = o;
  EXPECT_FALSE(j.contains("ambiguity"));
  EXPECT_FALSE(j["rules"].contains("ambiguity"));
  o.rules.ambiguity.enabled = true;
  o.ambiguity.all.wrongFlips = 2;
  j = o;
  ASSERT_TRUE(j.contains("ambiguity"));
  EXPECT_TRUE(j["rules"]["ambiguity"]["enabled"].get<bool>());
  const MatchOutcome back = j.get<MatchOutcome>();
  EXPECT_TRUE(back.rules.ambiguity.enabled);
  EXPECT_EQ(back.ambiguity.all.wrongFlips, 2);
}
} // namespace tessera
