#include "Modules/Infrastructure/GameControllerReturnProvider/GameControllerReturnProvider.h"

#include "Libs/Network/GameControlData.h"

#include <stdexcept>
#include <string>

namespace tessera
{
void GameControllerReturnProviderParameters::validate() const
{
  if(!(interval >= 0.5 && interval <= 2.0))
    throw std::invalid_argument("gameControllerReturnProvider: interval " + std::to_string(interval) +
                                " s outside 0.5..2 (the rules ask for 0.5 to 2 Hz)");
}

void GameControllerReturnProvider::update()
{
  const double now = frameInfo->time;
  GameControllerReturnPacket& out = *packet;
  out.send = status->connected && now - lastSent >= parameters->interval - 1e-9;
  if(!out.send)
    return;
  lastSent = now;
  gc::GameControlReturnData data;
  data.playerNum = static_cast<std::uint8_t>(gameState->number);
  data.teamNum = static_cast<std::uint8_t>(gameState->team);
  data.fallen = !torsoMatrix->isValid;
  const Pose2f& pose = robotPose->pose;
  data.pose = {1000.f * pose.translation.x(), 1000.f * pose.translation.y(), pose.rotation};
  const BallModel& ball = *ballModel;
  if(ball.lastSeen >= 0.0)
  {
    data.ballAge = static_cast<float>(now - ball.lastSeen);
    data.ball = {1000.f * ball.position.x(), 1000.f * ball.position.y()};
  }
  out.bytes = gc::encode(data);
  out.destination = status->gameController;
}

MAKE_MODULE(GameControllerReturnProvider)
} // namespace tessera
