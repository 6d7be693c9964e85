#include "Modules/Modeling/TeamSideEvidenceProvider/TeamSideEvidenceProvider.h"

#include "Framework/Validation.h"

#include <cmath>

namespace tessera
{
void TeamSideEvidenceProviderParameters::validate() const
{
  checkNonNegative("gain", gain);
  checkRange("minTeammateSideConfidence", minTeammateSideConfidence, 0.0, 1.0);
  checkAtLeast("minOutvoting", minOutvoting, 1);
  checkNonNegative("maxBallAge", maxBallAge);
  checkNonNegative("maxMessageAge", maxMessageAge);
  checkPositive("ballDeviation", ballDeviation);
  checkNonNegative("ballSpeed", ballSpeed);
  if(!(outlierProbability > 0.f && outlierProbability <= 1.f))
    throw ValueError("outlierProbability", "must lie in (0, 1], got " + std::to_string(outlierProbability));
}

float teammateMirroredLogOdds(const Pose2f& pose, float positionVariance, const Eigen::Vector2f& ball,
                              double ballSeenAt, const Teammate& teammate, const TeamSideEvidenceProviderParameters& p)
{
  const Eigen::Vector2f mine = pose * ball;
  const Eigen::Vector2f theirs = teammate.pose * teammate.ball;
  const float rolled = p.ballSpeed * static_cast<float>(std::abs(ballSeenAt - teammate.ballSeenAt));
  const float variance = p.ballDeviation * p.ballDeviation + rolled * rolled + std::max(0.f, positionVariance) +
                         teammate.deviation.head<2>().squaredNorm();
  const float right = p.outlierProbability + std::exp(-(mine - theirs).squaredNorm() / (2.f * variance));
  const float mirrored = p.outlierProbability + std::exp(-(mine + theirs).squaredNorm() / (2.f * variance));
  return std::log(mirrored) - std::log(right);
}

bool TeamSideEvidenceProvider::counts(const Teammate& t, double now) const
{
  return t.poseValid && !t.fallen && t.sideConfidence >= parameters->minTeammateSideConfidence &&
         now - t.receivedAt <= parameters->maxMessageAge && t.ballSeen && t.ballSeenAt >= 0.0 &&
         now - t.ballSeenAt <= parameters->maxBallAge;
}

void TeamSideEvidenceProvider::update()
{
  TeamSideEvidence& out = *evidence;
  out = {};
  const double now = frameInfo->time;
  const RobotPose& pose = *robotPose;
  const BallModel& ball = *ballModel;
  const bool ownBall = ball.lastSeen >= 0.0 && now - ball.lastSeen <= parameters->maxBallAge;
  const bool inPlay = gameState->phase == GamePhase::playing && !gameState->penalized;
  float agreeing = 0.f, mirrored = 0.f;
  for(const Teammate& teammate : teammates->teammates)
  {
    Word& word = words[teammate.number];
    if(teammate.receivedAt <= word.receivedAt)
      continue; // said already
    if(!inPlay || !pose.isValid || !ownBall || !counts(teammate, now))
    {
      ++out.teammatesIgnored;
      continue;
    }
    ++out.teammatesCounted;
    word = {teammate.receivedAt, teammateMirroredLogOdds(pose.pose, pose.covariance(0, 0) + pose.covariance(1, 1),
                                                         ball.position, ball.lastSeen, teammate, *parameters)};
    (word.logOdds > 0.f ? mirrored : agreeing) += word.logOdds;
  }
  if(mirrored > 0.f && sideConfidence->confidence >= parameters->minTeammateSideConfidence)
  {
    // Sure itself: mirrored only if enough sure teammates said so of late.
    int saying = 0;
    for(const auto& [number, word] : words)
      saying += word.logOdds > 0.f && now - word.receivedAt <= parameters->maxMessageAge ? 1 : 0;
    if(saying < parameters->minOutvoting)
      mirrored = 0.f;
  }
  out.mirroredLogOdds = parameters->gain * (agreeing + mirrored);
}

MAKE_MODULE(TeamSideEvidenceProvider)
} // namespace tessera
