#include "Platform/Nao/LolaClient.h"

#include "Platform/Log/LogFile.h"

#include <cerrno>
#include <cstring>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace tessera
{
namespace
{
std::string systemError()
{
  return std::strerror(errno);
}
} // namespace

LolaClient::LolaClient(std::string path) : path_(std::move(path))
{
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if(path_.size() >= sizeof(address.sun_path))
    throw LolaError("LoLA socket " + path_ + ": path too long for a Unix socket");
  std::memcpy(address.sun_path, path_.c_str(), path_.size() + 1);
  fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if(fd < 0)
    throw LolaError("LoLA socket " + path_ + ": cannot create a socket: " + systemError());
  if(::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0)
  {
    const std::string why = systemError();
    ::close(fd);
    fd = -1;
    throw LolaError("LoLA socket " + path_ + ": cannot connect: " + why +
                    " (is this a NAO V6 with LoLA running? Use --no-lola without it)");
  }
}

LolaClient::~LolaClient()
{
  if(fd >= 0)
    ::close(fd);
}

void LolaClient::shutdown()
{
  if(fd >= 0)
    ::shutdown(fd, SHUT_RDWR);
}

LolaSensors LolaClient::receive(int timeoutMs)
{
  for(;;)
  {
    if(!buffer.empty())
    {
      std::optional<std::size_t> size;
      try
      {
        size = messagePackValueSize(buffer.data(), buffer.size());
      }
      catch(const LogError& e)
      {
        throw LolaError("LoLA socket " + path_ + ": message " + std::to_string(received_) +
                        ": not MessagePack: " + e.what());
      }
      if(size)
      {
        nlohmann::json message;
        try
        {
          message = nlohmann::json::from_msgpack(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(*size));
        }
        catch(const nlohmann::json::exception& e)
        {
          throw LolaError("LoLA socket " + path_ + ": message " + std::to_string(received_) + ": " + e.what());
        }
        buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(*size));
        ++received_;
        try
        {
          return parseLolaSensors(message);
        }
        catch(const LolaError& e)
        {
          throw LolaError("LoLA socket " + path_ + ": message " + std::to_string(received_ - 1) + ": " + e.what());
        }
      }
    }
    pollfd waiting{fd, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, timeoutMs);
    if(ready < 0 && errno == EINTR)
      continue;
    if(ready < 0)
      throw LolaError("LoLA socket " + path_ + ": poll: " + systemError());
    if(ready == 0)
      throw LolaError("LoLA socket " + path_ + ": no sensor message for " + std::to_string(timeoutMs) + " ms");
    std::uint8_t chunk[4096];
    const ssize_t n = ::recv(fd, chunk, sizeof(chunk), 0);
    if(n < 0 && errno == EINTR)
      continue;
    if(n < 0)
      throw LolaError("LoLA socket " + path_ + ": receive: " + systemError());
    if(n == 0)
      throw LolaError("LoLA socket " + path_ + ": closed by LoLA after " + std::to_string(received_) + " messages" +
                      (buffer.empty() ? "" : " (in the middle of a message)"));
    buffer.insert(buffer.end(), chunk, chunk + n);
  }
}

void LolaClient::send(const LolaActuators& actuators)
{
  const std::vector<std::uint8_t> message = encodeLolaActuators(actuators);
  std::size_t sent = 0;
  while(sent < message.size())
  {
    const ssize_t n = ::send(fd, message.data() + sent, message.size() - sent, MSG_NOSIGNAL);
    if(n < 0 && errno == EINTR)
      continue;
    if(n < 0)
      throw LolaError("LoLA socket " + path_ + ": send: " + systemError());
    sent += static_cast<std::size_t>(n);
  }
}
} // namespace tessera
