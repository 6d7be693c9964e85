// A client of LoLA on its Unix stream socket (/tmp/robocup on a NAO V6): receives the
// robot's sensor messages and answers each with an actuator message. The stream carries
// one MessagePack map after the other; a message is whatever one complete map spans, so
// the client does not depend on LoLA's packet size.
#pragma once

#include "Platform/Nao/LolaMessages.h"

#include <string>
#include <vector>

namespace tessera
{
class LolaClient
{
public:
  /** Connects to the socket at `path`; a LolaError names the path and why if that fails. */
  explicit LolaClient(std::string path = "/tmp/robocup");
  ~LolaClient();
  LolaClient(const LolaClient&) = delete;
  LolaClient& operator=(const LolaClient&) = delete;

  /**
   * The next sensor message. Waits at most `timeoutMs` (LoLA sends every 12 ms); a
   * timeout, the peer closing the socket or a malformed message is a LolaError.
   */
  LolaSensors receive(int timeoutMs = 1000);
  /** Sends one actuator message. */
  void send(const LolaActuators& actuators);

  /** Makes a receive() blocked in another thread return (with a LolaError) and later ones fail. */
  void shutdown();

  const std::string& path() const { return path_; }
  /** Messages received so far. */
  std::int64_t received() const { return received_; }

private:
  std::string path_;
  int fd = -1;
  std::vector<std::uint8_t> buffer; // bytes received but not yet consumed
  std::int64_t received_ = 0;
};
} // namespace tessera
