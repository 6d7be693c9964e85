// A fake LoLA for tests: a thread serving a Unix stream socket the way the NAO V6 does (a
// MessagePack sensor map a message, built here by hand from the public description) and
// reading what the client answers. The LoLA client's tests and the recording of a robot log
// on the host (Tests/Evaluation/RobotLogTest.cpp) use it.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <poll.h>
#include <string>
#include <sys/socket.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace tessera::testing
{
/** A sensor map as LoLA sends it: every key, float arrays, Status as integers, RobotConfig as
 * strings. */
inline nlohmann::json sensorMap(float headYaw, float headPitch, float roll, float pitch, float charge)
{
  auto floats = [](std::size_t n, float value)
  {
    nlohmann::json a = nlohmann::json::array();
    for(std::size_t i = 0; i < n; ++i)
      a.push_back(value);
    return a;
  };
  nlohmann::json position = floats(25, 0.f);
  position[0] = headYaw;
  position[1] = headPitch;
  position[10] = 0.52f; // LKneePitch, sitting-ish
  nlohmann::json status = nlohmann::json::array();
  for(int i = 0; i < 25; ++i)
    status.push_back(i == 3 ? 1 : 0);
  return {{"RobotConfig", {"P0000074A05S93D00012", "6.0.0", "P0000073A06S93A00072", "6.0.2"}},
          {"Accelerometer", {0.1f, -0.2f, 9.81f}},
          {"Angles", {roll, pitch}},
          {"Battery", {charge, -1.5f, 128.f, 31.f}},
          {"Current", floats(25, 0.05f)},
          {"FSR", floats(8, 0.6f)},
          {"Gyroscope", {0.01f, -0.02f, 0.f}},
          {"Position", position},
          {"Sonar", {2.55f, 2.55f}},
          {"Stiffness", floats(25, 0.f)},
          {"Temperature", floats(25, 33.f)},
          {"Touch", floats(14, 0.f)},
          {"Status", status}};
}

inline std::vector<std::uint8_t> sensorMessage(float headYaw = 0.f, float headPitch = 0.f, float roll = 0.f,
                                               float pitch = 0.f, float charge = 0.72f)
{
  return nlohmann::json::to_msgpack(sensorMap(headYaw, headPitch, roll, pitch, charge));
}

inline void writeAll(int fd, const std::uint8_t* data, std::size_t size)
{
  while(size > 0)
  {
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    ASSERT_GT(n, 0);
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

/**
 * Reads one answer: bytes until they decode as one whole MessagePack value. This framing
 * (decode until it succeeds) is independent of the client's (it scans the value's headers).
 */
inline std::optional<std::vector<std::uint8_t>> readAnswer(int fd, int timeoutMs = 2000)
{
  std::vector<std::uint8_t> bytes;
  for(;;)
  {
    pollfd waiting{fd, POLLIN, 0};
    if(::poll(&waiting, 1, timeoutMs) <= 0)
      return std::nullopt;
    std::uint8_t chunk[512];
    const ssize_t n = ::recv(fd, chunk, sizeof(chunk), 0);
    if(n <= 0)
      return std::nullopt;
    bytes.insert(bytes.end(), chunk, chunk + n);
    if(!nlohmann::json::from_msgpack(bytes, true, false).is_discarded())
      return bytes;
  }
}

/** A fake LoLA: listens on a fresh socket path and runs `serve` on the first connection. */
class FakeLola
{
public:
  explicit FakeLola(std::function<void(int)> serve)
  {
    static std::atomic<int> counter{0};
    path = (std::filesystem::temp_directory_path() /
            ("tessera-lola-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
               .string();
    std::filesystem::remove(path);
    listener = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof(address.sun_path), "%s", path.c_str());
    EXPECT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    EXPECT_EQ(::listen(listener, 1), 0);
    thread = std::thread(
        [this, serve]
        {
          pollfd waiting{listener, POLLIN, 0};
          if(::poll(&waiting, 1, 5000) <= 0)
            return;
          const int peer = ::accept(listener, nullptr, nullptr);
          if(peer < 0)
            return;
          serve(peer);
          ::close(peer);
        });
  }
  ~FakeLola()
  {
    thread.join();
    ::close(listener);
    std::filesystem::remove(path);
  }
  std::string path;

private:
  int listener = -1;
  std::thread thread;
};

} // namespace tessera::testing
