// Provides TeamSideEvidence from Teammates, this robot's BallModel and RobotPose: whether
// the ball the teammates see agrees with this robot's ball as it is or mirrored through the
// field centre (B-Human's use of the team against the symmetric field). Each new message of a
// teammate that is itself sure of its side, upright, with a valid pose and a recent ball says
// once, for the two hypotheses "estimate right" (the balls lie together) and "estimate
// mirrored" (this robot's ball lies at the mirror image of theirs),
//   L = outlierProbability + exp(-d^2 / (2 sigma^2)),  d: the distance under the hypothesis,
// sigma^2 = ballDeviation^2 + (ballSpeed * seconds between the two sightings)^2 + both poses'
// position variances; its log-odds log L_mirrored - L_right (bounded by the outlier term: a
// false ball says little), times gain. A ball near the centre says nothing either way, as it
// should. Once a message, not once a cycle: a message is heard every few seconds (the budget)
// and says nothing new in the cycles between. A robot sure of its side itself is told it is
// mirrored only by minOutvoting sure teammates at once: one sure robot against another cannot
// say which of the two was moved (a mirror kidnap leaves both sure), and taking its word would
// flip the right one as often as the wrong one; a robot unsure of its side takes any sure
// teammate's word. Only in PLAYING, not penalized: before it the rules keep every robot on its
// own half, and the side is known.
#pragma once

#include "Framework/Module.h"
#include "Representations/Communication/Teammates.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Infrastructure/GameState.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/SideConfidence.h"
#include "Representations/Modeling/TeamSideEvidence.h"

#include <map>

namespace tessera
{
struct TeamSideEvidenceProviderParameters
{
  float gain = 0.f;                        // share of a message's log-odds taken in; 0: the team has no say
  float minTeammateSideConfidence = 0.95f; // a teammate (or this robot) less sure of its side is unsure
  int minOutvoting = 2;                    // sure teammates it takes to tell a sure robot it is mirrored
  float maxBallAge = 2.f;                  // s since a ball was seen (this robot's and the teammate's)
  float maxMessageAge = 3.f;               // s since the teammate's message
  float ballDeviation = 0.4f;              // m between two robots' estimates of the same ball, at rest
  float ballSpeed = 1.f;                   // m/s the ball may have rolled between the two sightings
  float outlierProbability = 0.05f;        // likelihood floor of either hypothesis (a false or stale ball)

  /** Throws ValueError naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(TeamSideEvidenceProviderParameters, gain, minTeammateSideConfidence, minOutvoting, maxBallAge,
                  maxMessageAge, ballDeviation, ballSpeed, outlierProbability)

/** One teammate's log-odds that `pose` is mirrored, from `ball` (robot frame) against the teammate's. */
float teammateMirroredLogOdds(const Pose2f& pose, float positionVariance, const Eigen::Vector2f& ball,
                              double ballSeenAt, const Teammate& teammate, const TeamSideEvidenceProviderParameters& p);

class TeamSideEvidenceProvider : public Module
{
  Requires<Teammates> teammates{this};
  Requires<FrameInfo> frameInfo{this};
  Uses<GameState> gameState{this};
  Uses<RobotPose> robotPose{this};
  Uses<BallModel> ballModel{this};
  Uses<SideConfidence> sideConfidence{this};
  Provides<TeamSideEvidence> evidence{this};
  Parameters<TeamSideEvidenceProviderParameters> parameters{this};

public:
  void update() override;

private:
  /** Whether `teammate` is sure of its side and has a recent ball (else it is ignored). */
  bool counts(const Teammate& teammate, double now) const;

  struct Word
  {
    double receivedAt = -1.0; // of the teammate's message last taken in
    float logOdds = 0.f;      // what it said
  };
  std::map<int, Word> words; // by player number
};
} // namespace tessera
