// The team's wireless network of a simulated match: a robot's broadcast reaches each
// teammate after `delay` s (plus a jitter uniform in [0, jitter)), or, with probability
// `loss`, not at all, each teammate's copy lost or not on its own (as a WLAN broadcast,
// which is not repeated, is lost at each receiver separately). The two teams' networks
// are apart (their ports differ). Draws come from a generator of its own, seeded by the
// match's seed, and only for messages sent: the same match gives the same deliveries, and a
// match whose robots send nothing draws nothing.
#pragma once

#include "Framework/Representation.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace tessera
{
struct TeamNetworkParameters
{
  double loss = 0.0;    // probability that a teammate's copy of a message is lost, 0..1
  double delay = 0.01;  // s from sending to arrival (a WLAN's few milliseconds)
  double jitter = 0.02; // s of further delay at most, uniform

  /** Throws std::invalid_argument naming the key of a value out of range. */
  void validate() const;
};
TESSERA_SERIALIZE(TeamNetworkParameters, loss, delay, jitter)

class TeamNetwork
{
public:
  /** A network among robots of the given teams (index: robot, value: its team). */
  TeamNetwork(const TeamNetworkParameters& parameters, std::vector<int> teams, std::uint32_t seed);

  /** Robot `sender` broadcasts `bytes` at `time`; returns how many teammates' copies were lost. */
  int broadcast(int sender, const std::vector<std::uint8_t>& bytes, double time);
  /** What reached robot `receiver` by `time`, in order of arrival, taken off the network. */
  std::vector<std::vector<std::uint8_t>> receive(int receiver, double time);
  /** Copies on their way. */
  std::size_t inFlight() const { return flying.size(); }

private:
  struct Copy
  {
    int receiver;
    double arrival;
    std::uint64_t order; // sending order: copies of equal arrival stay in it
    std::vector<std::uint8_t> bytes;
  };
  TeamNetworkParameters parameters;
  std::vector<int> teams;
  std::mt19937 random;
  std::vector<Copy> flying;
  std::uint64_t sent = 0;
};
} // namespace tessera
