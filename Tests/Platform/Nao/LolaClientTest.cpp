// The LoLA client and body against a fake LoLA: a thread serving a Unix stream socket the
// way the NAO V6 does (a MessagePack sensor map a message, built here by hand from the
// public description) and reading what the client answers.
#include "Platform/Nao/LolaClient.h"
#include "FakeLola.h"
#include "Platform/Nao/LolaBody.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>

using namespace tessera;
using namespace tessera::testing;

namespace
{
float at(const nlohmann::json& answer, const char* key, std::size_t index)
{
  return answer.at(key).at(index).get<float>();
}
} // namespace

TEST(LolaClient, ReadsEverySensorArrayOfAMessage)
{
  FakeLola lola(
      [](int fd)
      {
        const std::vector<std::uint8_t> message = sensorMessage(0.3f, -0.2f, 0.05f, -0.1f, 0.72f);
        writeAll(fd, message.data(), message.size());
        readAnswer(fd, 1000); // the client closes without answering; wait for that
      });
  LolaClient client(lola.path);
  const LolaSensors sensors = client.receive();
  EXPECT_FLOAT_EQ(sensors[LolaJoint::headYaw], 0.3f);
  EXPECT_FLOAT_EQ(sensors[LolaJoint::headPitch], -0.2f);
  EXPECT_FLOAT_EQ(sensors[LolaJoint::lKneePitch], 0.52f);
  EXPECT_FLOAT_EQ(sensors.angles[0], 0.05f);
  EXPECT_FLOAT_EQ(sensors.angles[1], -0.1f);
  EXPECT_FLOAT_EQ(sensors.accelerometer[2], 9.81f);
  EXPECT_FLOAT_EQ(sensors.gyroscope[1], -0.02f);
  EXPECT_FLOAT_EQ(sensors.battery[0], 0.72f);
  EXPECT_FLOAT_EQ(sensors.battery[2], 128.f);
  EXPECT_FLOAT_EQ(sensors.fsr[7], 0.6f);
  EXPECT_FLOAT_EQ(sensors.sonar[1], 2.55f);
  EXPECT_FLOAT_EQ(sensors.temperature[24], 33.f);
  EXPECT_FLOAT_EQ(sensors.status[3], 1.f); // sent as an integer
  EXPECT_FLOAT_EQ(sensors.status[4], 0.f);
  ASSERT_EQ(sensors.robotConfig.size(), 4u);
  EXPECT_EQ(sensors.robotConfig[3], "6.0.2");
  EXPECT_EQ(client.received(), 1);
}

TEST(LolaClient, FindsMessagesHoweverTheStreamSplitsThem)
{
  // One message in three pieces with pauses, then two messages in one write.
  FakeLola lola(
      [](int fd)
      {
        const std::vector<std::uint8_t> first = sensorMessage(0.1f), second = sensorMessage(0.2f),
                                        third = sensorMessage(0.3f);
        writeAll(fd, first.data(), 1);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        writeAll(fd, first.data() + 1, 400);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        writeAll(fd, first.data() + 401, first.size() - 401);
        std::vector<std::uint8_t> both = second;
        both.insert(both.end(), third.begin(), third.end());
        writeAll(fd, both.data(), both.size());
        readAnswer(fd, 1000);
      });
  LolaClient client(lola.path);
  EXPECT_FLOAT_EQ(client.receive()[LolaJoint::headYaw], 0.1f);
  EXPECT_FLOAT_EQ(client.receive()[LolaJoint::headYaw], 0.2f);
  EXPECT_FLOAT_EQ(client.receive()[LolaJoint::headYaw], 0.3f);
}

TEST(LolaClient, AnswersWithEveryActuatorKeyInFloat32)
{
  std::optional<std::vector<std::uint8_t>> answer;
  {
    FakeLola lola(
        [&](int fd)
        {
          const std::vector<std::uint8_t> message = sensorMessage();
          writeAll(fd, message.data(), message.size());
          answer = readAnswer(fd);
        });
    LolaClient client(lola.path);
    client.receive();
    LolaActuators actuators;
    actuators.position[static_cast<std::size_t>(LolaJoint::rHand)] = 0.25f;
    actuators.stiffness[static_cast<std::size_t>(LolaJoint::headPitch)] = 0.75f;
    actuators.rEye[23] = 1.f;
    actuators.sonar = {true, false};
    client.send(actuators);
  }
  ASSERT_TRUE(answer);
  const nlohmann::json map = nlohmann::json::from_msgpack(*answer);
  const std::map<std::string, std::size_t> sizes = {{"Position", 25}, {"Stiffness", 25}, {"Chest", 3}, {"LEar", 10},
                                                    {"REar", 10},     {"LEye", 24},      {"REye", 24}, {"LFoot", 3},
                                                    {"RFoot", 3},     {"Skull", 12},     {"Sonar", 2}};
  ASSERT_EQ(map.size(), sizes.size());
  for(const auto& [key, size] : sizes)
  {
    ASSERT_TRUE(map.contains(key)) << key;
    EXPECT_EQ(map[key].size(), size) << key;
  }
  EXPECT_FLOAT_EQ(at(map, "Position", 24), 0.25f);
  EXPECT_FLOAT_EQ(at(map, "Stiffness", 1), 0.75f);
  EXPECT_FLOAT_EQ(at(map, "REye", 23), 1.f);
  EXPECT_TRUE(map["Sonar"][0].get<bool>());
  EXPECT_FALSE(map["Sonar"][1].get<bool>());
  // Worked out by hand: a fixmap header; the keys, 69 bytes with their fixstr headers;
  // 139 floats of 5 bytes (0xca + 4) in arrays with 3-byte (array16, >15 items: Position,
  // Stiffness, LEye, REye) or 1-byte headers; 2 one-byte booleans: 786. Float64 would be 556 more.
  EXPECT_EQ(answer->size(), 1u + 69u + 139u * 5u + 4u * 3u + 7u * 1u + 2u);
}

TEST(LolaClient, ErrorsNameTheSocketAndWhatIsWrong)
{
  try
  {
    LolaClient client("/tmp/tessera-no-such-lola-socket");
    FAIL() << "connected to a socket that does not exist";
  }
  catch(const LolaError& e)
  {
    EXPECT_NE(std::string(e.what()).find("/tmp/tessera-no-such-lola-socket"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot connect"), std::string::npos) << e.what();
  }

  auto failure = [](std::function<void(int)> serve, int timeoutMs = 1000)
  {
    FakeLola lola(serve);
    LolaClient client(lola.path);
    try
    {
      client.receive(timeoutMs);
    }
    catch(const LolaError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = failure(
      [](int fd)
      {
        nlohmann::json map = sensorMap(0, 0, 0, 0, 1);
        map.erase("Angles");
        const auto bytes = nlohmann::json::to_msgpack(map);
        writeAll(fd, bytes.data(), bytes.size());
      });
  EXPECT_NE(missing.find("no key \"Angles\""), std::string::npos) << missing;

  const std::string wrongSize = failure(
      [](int fd)
      {
        nlohmann::json map = sensorMap(0, 0, 0, 0, 1);
        map["Position"].erase(0);
        const auto bytes = nlohmann::json::to_msgpack(map);
        writeAll(fd, bytes.data(), bytes.size());
      });
  EXPECT_NE(wrongSize.find("\"Position\" should be an array of 25 numbers, is an array of 24"), std::string::npos)
      << wrongSize;

  const std::string closed = failure(
      [](int fd)
      {
        const auto bytes = sensorMessage();
        writeAll(fd, bytes.data(), bytes.size() / 2);
      });
  EXPECT_NE(closed.find("closed by LoLA after 0 messages (in the middle of a message)"), std::string::npos) << closed;

  const std::string silent = failure([](int) { std::this_thread::sleep_for(std::chrono::milliseconds(200)); }, 50);
  EXPECT_NE(silent.find("no sensor message for 50 ms"), std::string::npos) << silent;
}

TEST(LolaActuators, HeadApproachesTheTargetAtItsSpeedWithinTheLimits)
{
  LolaSensors sensors;
  sensors.position[static_cast<std::size_t>(LolaJoint::lKneePitch)] = 0.52f;
  sensors.battery[0] = 0.72f;
  float yaw = 0.f, pitch = 0.f;
  const HeadTarget target{0.03f, 1.f, 1.f}; // pitch beyond the 0.5149 rad limit
  const LolaActuators first = lolaActuators(sensors, target, 0.012f, {0.6f, 0.f}, yaw, pitch);
  EXPECT_FLOAT_EQ(first.position[0], 0.012f); // 1 rad/s for 12 ms
  EXPECT_FLOAT_EQ(first.position[1], 0.012f);
  EXPECT_FLOAT_EQ(first.stiffness[0], 0.6f);
  EXPECT_FLOAT_EQ(first.stiffness[1], 0.6f);
  EXPECT_FLOAT_EQ(first.stiffness[10], 0.f);
  EXPECT_FLOAT_EQ(first.position[10], 0.52f); // the body holds what it measures
  for(int i = 0; i < 10; ++i)
    EXPECT_FLOAT_EQ(first.lEar[static_cast<std::size_t>(i)], i < 7 ? 1.f : 0.f) << i; // 72 %: 7 of 10
  LolaActuators last;
  for(int i = 0; i < 100; ++i)
    last = lolaActuators(sensors, target, 0.012f, {0.6f, 0.f}, yaw, pitch);
  EXPECT_FLOAT_EQ(last.position[0], 0.03f);
  EXPECT_FLOAT_EQ(last.position[1], headPitchMax);
}

TEST(LolaBody, AnswersEveryMessageAndMovesTheHeadAsRequested)
{
  // The fake robot's head starts at yaw 0.1; the body is asked for yaw -0.2 at 2 rad/s,
  // which is 0.024 rad a LoLA period: 12.5 periods, so the 13th answer reaches it.
  constexpr int messages = 40;
  std::vector<float> commandedYaw;
  std::vector<float> headStiffness;
  std::atomic<bool> targetSet{false};
  std::atomic<int> answers{0}; // read by the fake LoLA
  {
    FakeLola lola(
        [&](int fd)
        {
          for(int i = 0; i < messages; ++i)
          {
            const std::vector<std::uint8_t> message = sensorMessage(0.1f, 0.f, 0.02f, 0.03f, 0.72f);
            writeAll(fd, message.data(), message.size());
            const auto answer = readAnswer(fd);
            if(!answer)
              return;
            const nlohmann::json map = nlohmann::json::from_msgpack(*answer);
            if(i > 0) // the first answer holds the head where it is
              commandedYaw.push_back(at(map, "Position", 0));
            headStiffness.push_back(at(map, "Stiffness", 0));
            ++answers;
            // Wait for the target before the next message so that the ramp starts at a known
            // answer.
            while(i == 0 && !targetSet)
              std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
          readAnswer(fd, 200);
        });
    LolaBody body(lola.path, {0.6f, 0.f});
    body.setHeadTarget({-0.2f, 0.f, 2.f});
    targetSet = true;
    // The body counts a message before it answers it: wait for the last answer too, else the body
    // may stop between the two.
    for(int wait = 0; wait < 2000 && (body.latest().messages < messages || answers < messages); ++wait)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const LolaBody::Reading reading = body.latest();
    EXPECT_EQ(reading.messages, messages);
    EXPECT_FLOAT_EQ(reading.sensors.angles[1], 0.03f);
  } // the body stops, then the fake LoLA
  ASSERT_EQ(headStiffness.size(), static_cast<std::size_t>(messages));
  for(const float stiffness : headStiffness)
    EXPECT_FLOAT_EQ(stiffness, 0.6f);
  // From the second answer on, each steps 0.024 rad from 0.1 towards -0.2.
  ASSERT_GE(commandedYaw.size(), 15u);
  for(std::size_t i = 0; i < 12; ++i)
    EXPECT_NEAR(commandedYaw[i], 0.1f - 0.024f * static_cast<float>(i + 1), 1e-5f) << i;
  for(std::size_t i = 12; i < commandedYaw.size(); ++i)
    EXPECT_FLOAT_EQ(commandedYaw[i], -0.2f) << i;
}
