// The robot's program on this computer, over loopback UDP: `tessera --no-camera --scenario
// GameController` hears a GameController packet (built here byte by byte from the offsets of
// RoboCupGameControlData version 18, independently of Libs/Network), changes its game state,
// warns of a bad packet, and sends its RoboCupGameControlReturnData (version 4) to the port it
// was told, where this test, as the GameController, receives it and reads it by the header's
// offsets. Ports are picked free by the system, so that tests running side by side do not meet.
#include "AppRun.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
const std::filesystem::path bin = TESSERA_BINARY_DIR "/bin";

struct Socket
{
  int fd = socket(AF_INET, SOCK_DGRAM, 0);
  int port = 0;
  explicit Socket(int bindPort = 0)
  {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(bindPort));
    bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
    socklen_t length = sizeof(a);
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &length);
    port = ntohs(a.sin_port);
    timeval timeout{0, 100000}; // 0.1 s
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  }
  ~Socket() { close(fd); }
  void sendTo(int toPort, const std::vector<std::uint8_t>& bytes) const
  {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<std::uint16_t>(toPort));
    sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  }
  std::vector<std::uint8_t> receive() const
  {
    std::vector<std::uint8_t> buffer(2048);
    const ssize_t size = recv(fd, buffer.data(), buffer.size(), 0);
    buffer.resize(size > 0 ? static_cast<std::size_t>(size) : 0);
    return buffer;
  }
};

/** A free UDP port now (the system's pick for port 0). */
int freePort()
{
  Socket s;
  return s.port;
}

/** Team 1 (player 1 playing) against team 2, in `state`; 118 bytes by the header's offsets. */
std::vector<std::uint8_t> packet(std::uint8_t state, std::uint8_t number)
{
  std::vector<std::uint8_t> b(118, 0);
  std::memcpy(b.data(), "RGme", 4);
  b[4] = 18;     // version
  b[5] = number; // packetNumber
  b[6] = 5;      // playersPerTeam
  b[10] = state;
  b[12] = 1;                  // firstHalf
  b[13] = 1;                  // kickingTeam
  b[14] = 0x58, b[15] = 0x02; // secsRemaining 600
  b[18] = 1;                  // teams[0].teamNumber
  b[21] = 1;                  // teams[0].goalkeeper
  b[26] = 0xB0, b[27] = 0x04; // teams[0].messageBudget 1200
  b[68] = 2;                  // teams[1].teamNumber
  b[71] = 1;
  return b;
}

float floatAt(const std::vector<std::uint8_t>& b, std::size_t at)
{
  const std::uint32_t bits =
      b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
  float value;
  std::memcpy(&value, &bits, 4);
  return value;
}

using tessera::apptest::readText;
} // namespace

TEST(TesseraGameController, TheRobotHearsTheGameControllerOnLoopbackAndAnswersIt)
{
  const Socket gameController; // the test: sends from here, receives the return packets here
  const int dataPort = freePort(), teamPort = freePort();
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("tessera-gc-" + std::to_string(getpid()));
  std::filesystem::create_directories(out);
  const std::string command = "cd " TESSERA_SOURCE_DIR " && exec " + (bin / "tessera").string() +
                              " --no-camera --scenario GameController --no-save-model --frames 150" + " --gc-port " +
                              std::to_string(dataPort) + " --gc-return-port " + std::to_string(gameController.port) +
                              " --team-port-base " + std::to_string(teamPort - 1) + " >" +
                              (out / "stdout.txt").string() + " 2>" + (out / "stderr.txt").string();
  const pid_t robot = fork();
  ASSERT_GE(robot, 0);
  if(robot == 0)
  {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }

  // Once it says it runs (its sockets are bound by then), for 3.5 s: a bad packet and READY, then
  // PLAYING, twice a second (the GameController's rate).
  for(int wait = 0; wait < 200 && readText(out / "stdout.txt").find("tessera: robot") == std::string::npos; ++wait)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::vector<std::vector<std::uint8_t>> returns;
  std::vector<std::uint8_t> wrongVersion = packet(3, 0);
  wrongVersion[4] = 17;
  for(int i = 0; i < 35; ++i)
  {
    if(i % 5 == 0)
    {
      gameController.sendTo(dataPort, wrongVersion);
      gameController.sendTo(dataPort, packet(i < 15 ? 1 : 3, static_cast<std::uint8_t>(i)));
    }
    if(std::vector<std::uint8_t> r = gameController.receive(); !r.empty())
      returns.push_back(r);
  }
  int status = 0;
  waitpid(robot, &status, 0);
  const std::string stdoutText = readText(out / "stdout.txt"), stderrText = readText(out / "stderr.txt");
  std::filesystem::remove_all(out);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << stdoutText << stderrText;

  EXPECT_NE(stdoutText.find("tessera: game state ready"), std::string::npos) << stdoutText;
  EXPECT_NE(stdoutText.find("tessera: game state playing"), std::string::npos) << stdoutText;
  EXPECT_LT(stdoutText.find("game state ready"), stdoutText.find("game state playing"));
  EXPECT_NE(stderrText.find("bad GameController packet(s); the last: version 17, not 18 (from 127.0.0.1)"),
            std::string::npos)
      << stderrText;

  // About one a second (GameControllerReturnProvider's interval) for the ~3 s it heard a GameController.
  ASSERT_GE(returns.size(), 2u);
  EXPECT_LE(returns.size(), 5u);
  for(const std::vector<std::uint8_t>& r : returns)
  {
    ASSERT_EQ(r.size(), 32u);
    EXPECT_EQ(std::string(r.begin(), r.begin() + 4), "RGrt");
    EXPECT_EQ(r[4], 4);            // version
    EXPECT_EQ(r[5], 1);            // playerNum: Config's default player
    EXPECT_EQ(r[6], 1);            // teamNum
    EXPECT_EQ(r[7], 0);            // not fallen (TorsoMatrix keeps its default, upright)
    EXPECT_EQ(floatAt(r, 8), 0.f); // pose x, y (mm), theta: RobotPose's default
    EXPECT_EQ(floatAt(r, 12), 0.f);
    EXPECT_EQ(floatAt(r, 16), 0.f);
    EXPECT_EQ(floatAt(r, 20), -1.f); // ballAge: never seen
  }
}
