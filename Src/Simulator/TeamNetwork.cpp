#include "Simulator/TeamNetwork.h"

#include <algorithm>
#include <stdexcept>

namespace tessera
{
void TeamNetworkParameters::validate() const
{
  if(!(loss >= 0.0 && loss <= 1.0))
    throw std::invalid_argument("teamNetwork: loss " + std::to_string(loss) + " outside 0..1");
  if(!(delay >= 0.0 && delay <= 10.0))
    throw std::invalid_argument("teamNetwork: delay " + std::to_string(delay) + " s outside 0..10");
  if(!(jitter >= 0.0 && jitter <= 10.0))
    throw std::invalid_argument("teamNetwork: jitter " + std::to_string(jitter) + " s outside 0..10");
}

TeamNetwork::TeamNetwork(const TeamNetworkParameters& parameters, std::vector<int> teams, std::uint32_t seed)
    : parameters(parameters), teams(std::move(teams)), random(seed ^ 0x7ea3c0deu)
{
  parameters.validate();
}

int TeamNetwork::broadcast(int sender, const std::vector<std::uint8_t>& bytes, double time)
{
  int lost = 0;
  for(std::size_t receiver = 0; receiver < teams.size(); ++receiver)
  {
    if(static_cast<int>(receiver) == sender || teams[receiver] != teams[static_cast<std::size_t>(sender)])
      continue;
    const double draw = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    const double jitter = std::uniform_real_distribution<double>(0.0, 1.0)(random) * parameters.jitter;
    if(draw < parameters.loss)
    {
      ++lost;
      continue;
    }
    flying.push_back({static_cast<int>(receiver), time + parameters.delay + jitter, sent, bytes});
  }
  ++sent;
  return lost;
}

std::vector<std::vector<std::uint8_t>> TeamNetwork::receive(int receiver, double time)
{
  std::vector<Copy> arrived;
  auto here = [&](const Copy& c) { return c.receiver == receiver && c.arrival <= time + 1e-9; };
  std::copy_if(flying.begin(), flying.end(), std::back_inserter(arrived), here);
  flying.erase(std::remove_if(flying.begin(), flying.end(), here), flying.end());
  std::sort(arrived.begin(), arrived.end(),
            [](const Copy& a, const Copy& b)
            { return a.arrival != b.arrival ? a.arrival < b.arrival : a.order < b.order; });
  std::vector<std::vector<std::uint8_t>> messages;
  for(Copy& c : arrived)
    messages.push_back(std::move(c.bytes));
  return messages;
}
} // namespace tessera
