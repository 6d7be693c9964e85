#include "Modules/Communication/TeamMessageSender/TeamMessageSender.h"

#include "Libs/Network/TeamMessage.h"
#include "Tools/Background/BackgroundSharing.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tessera
{
void TeamMessageSenderParameters::validate() const
{
  if(reserve < 0)
    throw std::invalid_argument("teamMessageSender: reserve must be >= 0");
  if(!(minInterval > 0.0))
    throw std::invalid_argument("teamMessageSender: minInterval must be > 0 s");
  if(!(halfDuration >= 0.0))
    throw std::invalid_argument("teamMessageSender: halfDuration must be >= 0 s");
  if(!(minTeachingSideConfidence >= 0.f && minTeachingSideConfidence <= 1.f))
    throw std::invalid_argument("teamMessageSender: minTeachingSideConfidence must lie in [0, 1]");
}

void TeamMessageSender::update()
{
  const TeamMessageSenderParameters& p = *parameters;
  const GameState& game = *gameState;
  const GameControllerStatus& gc = *status;
  const double now = frameInfo->time;
  TeamMessageOutbox& out = *outbox;
  out.send = false;

  const bool playing =
      game.phase == GamePhase::ready || game.phase == GamePhase::set || game.phase == GamePhase::playing;
  const double secondsLeft = game.secondsRemaining + (gc.firstHalf ? p.halfDuration : 0.0);
  const double interval =
      team::sendInterval({p.reserve, p.minInterval}, gc.messageBudget, secondsLeft, gc.teammatesPlaying);
  out.nextSend = std::isfinite(interval) ? lastSent + interval : -1.0;
  if(!gc.connected || !playing || game.penalized || !std::isfinite(interval) || now < lastSent + interval - 1e-9)
    return;

  team::TeamMessage m;
  m.playerNumber = game.number;
  const RobotPose& pose = *robotPose;
  m.poseValid = pose.isValid;
  m.x = pose.pose.translation.x();
  m.y = pose.pose.translation.y();
  m.rotation = pose.pose.rotation;
  m.deviationX = std::sqrt(std::max(0.f, pose.covariance(0, 0)));
  m.deviationY = std::sqrt(std::max(0.f, pose.covariance(1, 1)));
  m.deviationRotation = std::sqrt(std::max(0.f, pose.covariance(2, 2)));
  m.sideConfidence = sideConfidence->confidence;
  const BallModel& ball = *ballModel;
  m.ballSeen = ball.lastSeen >= 0.0;
  if(m.ballSeen)
  {
    m.ballX = ball.position.x();
    m.ballY = ball.position.y();
    m.ballAge = static_cast<float>(now - ball.lastSeen);
  }
  m.role = static_cast<int>(behaviorStatus->role);
  m.fallen = !torsoMatrix->isValid;
  m.sequence = sequence++;
  if(p.shareBackground && pose.isValid && m.sideConfidence >= p.minTeachingSideConfidence)
  {
    // Teammates start a fifth of the ring apart by player number, so that together they cover it sooner.
    const BackgroundModel& model = *backgroundModel;
    if(nextColumn < 0)
      nextColumn = (game.number - 1) * model.columns / 5;
    m.background = nextTeachingRun(model, nextColumn, team::maxBlockSize);
  }
  out.bytes = team::encode(m);
  out.send = true;
  ++out.sent;
  lastSent = now;
  out.nextSend = now + interval;
}

MAKE_MODULE(TeamMessageSender)
} // namespace tessera
