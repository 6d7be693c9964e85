// A non-blocking IPv4 UDP socket (POSIX): bound to a port on every interface, broadcast
// allowed, reading every datagram that is waiting, sending to an address and port.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tessera
{
struct ReceivedDatagram
{
  std::vector<std::uint8_t> bytes; // up to 65507: longer than expected is the receiver's to reject
  std::string sender;              // dotted IPv4 address
};

class UdpSocket
{
public:
  /** Binds `port` (0: any free port) on every interface; throws std::runtime_error naming the port. */
  explicit UdpSocket(int port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /** What has arrived since the last call, oldest first; never waits. */
  std::vector<ReceivedDatagram> receiveAll();
  /** Sends `bytes` to `address` (dotted IPv4, broadcast addresses too) and `port`; false if it could not. */
  bool sendTo(const std::string& address, int port, const std::vector<std::uint8_t>& bytes);
  /** The port bound (the one chosen for port 0). */
  int port() const { return port_; }

private:
  int descriptor = -1;
  int port_ = 0;
};
} // namespace tessera
