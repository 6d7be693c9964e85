#include "Platform/Nao/UdpSocket.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace tessera
{
UdpSocket::UdpSocket(int port)
{
  if(port < 0 || port > 65535)
    throw std::runtime_error("UDP port " + std::to_string(port) + " outside 0..65535");
  descriptor = socket(AF_INET, SOCK_DGRAM, 0);
  if(descriptor < 0)
    throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  const int yes = 1;
  // Several programs on one robot (or tests on one host) may listen to the same broadcasts.
  setsockopt(descriptor, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  setsockopt(descriptor, SOL_SOCKET, SO_BROADCAST, &yes, sizeof(yes));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if(bind(descriptor, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0 ||
     fcntl(descriptor, F_SETFL, fcntl(descriptor, F_GETFL) | O_NONBLOCK) != 0)
  {
    const std::string why = std::strerror(errno);
    close(descriptor);
    throw std::runtime_error("cannot bind UDP port " + std::to_string(port) + ": " + why);
  }
  socklen_t length = sizeof(address);
  getsockname(descriptor, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

UdpSocket::~UdpSocket()
{
  if(descriptor >= 0)
    close(descriptor);
}

std::vector<ReceivedDatagram> UdpSocket::receiveAll()
{
  std::vector<ReceivedDatagram> received;
  std::vector<std::uint8_t> buffer(65536);
  for(;;)
  {
    sockaddr_in from{};
    socklen_t length = sizeof(from);
    const ssize_t size =
        recvfrom(descriptor, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &length);
    if(size < 0) // EAGAIN: nothing more; any other error: the next cycle tries again
      break;
    char sender[INET_ADDRSTRLEN] = "";
    inet_ntop(AF_INET, &from.sin_addr, sender, sizeof(sender));
    received.push_back({std::vector<std::uint8_t>(buffer.begin(), buffer.begin() + size), sender});
  }
  return received;
}

bool UdpSocket::sendTo(const std::string& address, int port, const std::vector<std::uint8_t>& bytes)
{
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  if(inet_pton(AF_INET, address.c_str(), &to.sin_addr) != 1)
    return false;
  return sendto(descriptor, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to)) ==
         static_cast<ssize_t>(bytes.size());
}
} // namespace tessera
