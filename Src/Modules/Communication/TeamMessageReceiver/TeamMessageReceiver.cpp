#include "Modules/Communication/TeamMessageReceiver/TeamMessageReceiver.h"

#include "Libs/Network/TeamMessage.h"

#include <algorithm>
#include <stdexcept>

namespace tessera
{
void TeamMessageReceiverParameters::validate() const
{
  if(!(forgetAfter > 0.0))
    throw std::invalid_argument("teamMessageReceiver: forgetAfter must be > 0 s");
}

void TeamMessageReceiver::update()
{
  const double now = frameInfo->time;
  std::vector<Teammate>& known = teammates->teammates;
  std::vector<SharedTile>& taught = sharedBackground->tiles;
  taught.clear();
  for(const Datagram& datagram : inbox->datagrams)
  {
    const gc::Decoded<team::TeamMessage> decoded = team::decode(datagram.bytes);
    if(!decoded.value)
    {
      ++teammates->rejected;
      continue;
    }
    const team::TeamMessage& m = *decoded.value;
    if(m.playerNumber == gameState->number)
      continue;
    ++teammates->received;
    auto it = std::find_if(known.begin(), known.end(), [&](const Teammate& t) { return t.number == m.playerNumber; });
    if(it == known.end())
      it = known.insert(std::upper_bound(known.begin(), known.end(), m.playerNumber,
                                         [](int number, const Teammate& t) { return number < t.number; }),
                        Teammate{});
    Teammate& t = *it;
    t.number = m.playerNumber;
    t.role = static_cast<Role>(m.role);
    t.poseValid = m.poseValid;
    t.fallen = m.fallen;
    t.pose = Pose2f(m.rotation, m.x, m.y);
    t.deviation = Eigen::Vector3f(m.deviationX, m.deviationY, m.deviationRotation);
    t.sideConfidence = m.sideConfidence;
    t.ballSeen = m.ballSeen;
    t.ball = Eigen::Vector2f(m.ballX, m.ballY);
    t.ballSeenAt = m.ballSeen ? now - m.ballAge : -1.0;
    t.receivedAt = now;
    t.sequence = m.sequence;
    if(m.background)
    {
      const team::SharedTilesBlock& block = *m.background;
      for(std::size_t i = 0; i < block.tiles.size(); ++i)
      {
        const int k = static_cast<int>(i) / block.wallRows;
        taught.push_back({m.playerNumber, block.wallRows, block.wallColumns, static_cast<int>(i) % block.wallRows,
                          (block.firstColumn + k) % block.wallColumns, block.tiles[i].timesSeen,
                          block.tiles[i].histogram, m.sideConfidence});
      }
    }
  }
  known.erase(std::remove_if(known.begin(), known.end(),
                             [&](const Teammate& t) { return now - t.receivedAt > parameters->forgetAfter; }),
              known.end());
}

MAKE_MODULE(TeamMessageReceiver)
} // namespace tessera
