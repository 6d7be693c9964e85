// The team message against bytes worked out by hand from its layout (Libs/Network/TeamMessage.h),
// its round trip within the quantization, its size within the SPL's 128 bytes, and malformed
// messages rejected.
#include "Libs/Network/TeamMessage.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
team::TeamMessage example()
{
  team::TeamMessage m;
  m.playerNumber = 4;
  m.poseValid = true;
  m.ballSeen = true;
  m.role = 3; // defender
  m.x = -1.234f;
  m.y = 0.5f;
  m.rotation = -3.1f;
  m.deviationX = 0.12f;
  m.deviationY = 0.3f;
  m.deviationRotation = 0.05f;
  m.sideConfidence = 0.8f;
  m.ballX = 2.f;
  m.ballY = -0.25f;
  m.ballAge = 0.37f;
  m.sequence = 258;
  return m;
}
} // namespace

TEST(TeamMessage, EncodingWritesEachFieldAtItsOffset)
{
  // -1234 mm = 0xFB2E; 500 = 0x01F4; -31000 (1e-4 rad) = 0x86E8; 0.8 * 255 = 204; 2000 = 0x07D0;
  // -250 = 0xFF06; 37 (10 ms) = 0x0025; 258 = 0x0102.
  const std::vector<std::uint8_t> expected = {'T', 'S', 1, 4,   0b011, 3,    0x2E, 0xFB, 0xF4, 0x01, 0xE8, 0x86,
                                              12,  30,  5, 204, 0xD0,  0x07, 0x06, 0xFF, 0x25, 0x00, 0x02, 0x01};
  const std::vector<std::uint8_t> bytes = team::encode(example());
  ASSERT_EQ(bytes.size(), expected.size());
  for(std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(static_cast<int>(bytes[i]), static_cast<int>(expected[i])) << "at offset " << i;
}

TEST(TeamMessage, ARoundTripKeepsEveryFieldWithinItsQuantization)
{
  const team::TeamMessage in = example();
  const auto out = team::decode(team::encode(in));
  ASSERT_TRUE(out.value) << out.error;
  const team::TeamMessage& m = *out.value;
  EXPECT_EQ(m.playerNumber, 4);
  EXPECT_TRUE(m.poseValid);
  EXPECT_TRUE(m.ballSeen);
  EXPECT_FALSE(m.fallen);
  EXPECT_EQ(m.role, 3);
  EXPECT_NEAR(m.x, in.x, 0.0005f);
  EXPECT_NEAR(m.y, in.y, 0.0005f);
  EXPECT_NEAR(m.rotation, in.rotation, 0.00005f);
  EXPECT_NEAR(m.deviationX, in.deviationX, 0.005f);
  EXPECT_NEAR(m.deviationY, in.deviationY, 0.005f);
  EXPECT_NEAR(m.deviationRotation, in.deviationRotation, 0.005f);
  EXPECT_NEAR(m.sideConfidence, in.sideConfidence, 0.5f / 255.f);
  EXPECT_NEAR(m.ballX, in.ballX, 0.0005f);
  EXPECT_NEAR(m.ballY, in.ballY, 0.0005f);
  EXPECT_NEAR(m.ballAge, in.ballAge, 0.005f);
  EXPECT_EQ(m.sequence, 258);
}

TEST(TeamMessage, ItFitsTheSplsPayloadAndSaturatesWhatDoesNotFitItsFields)
{
  EXPECT_EQ(team::size, 24u);
  EXPECT_LE(team::size, gc::teamMessageMaxSize);
  team::TeamMessage m;
  m.x = 100.f;              // beyond +-32.767 m
  m.deviationX = 9.f;       // beyond 2.55 m
  m.sideConfidence = 2.f;   // beyond 1
  m.ballAge = 1e6f;         // beyond 655 s: as never seen
  m.rotation = 3.14159274f; // float pi rounds to 31416, the edge
  const auto out = team::decode(team::encode(m));
  ASSERT_TRUE(out.value) << out.error;
  EXPECT_NEAR(out.value->x, 32.767f, 1e-4f);
  EXPECT_NEAR(out.value->deviationX, 2.55f, 1e-4f);
  EXPECT_FLOAT_EQ(out.value->sideConfidence, 1.f);
  EXPECT_LT(out.value->ballAge, 0.f);
  EXPECT_NEAR(out.value->rotation, 3.1416f, 1e-4f);
  team::TeamMessage never;
  EXPECT_LT(team::decode(team::encode(never)).value->ballAge, 0.f);
}

TEST(TeamMessage, MalformedMessagesAreRejectedWithTheReason)
{
  const std::vector<std::uint8_t> good = team::encode(example());
  auto error = [](const std::vector<std::uint8_t>& bytes) { return team::decode(bytes).error; };
  EXPECT_EQ(error(std::vector<std::uint8_t>(good.begin(), good.end() - 1)), "size 23 bytes, not 24");
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_EQ(error(longer), "size 25 bytes, not 24");
  auto with = [&](std::size_t at, std::uint8_t value)
  {
    std::vector<std::uint8_t> bytes = good;
    bytes[at] = value;
    return bytes;
  };
  EXPECT_EQ(error(with(1, 'X')), "magic is not TS");
  EXPECT_EQ(error(with(2, 2)), "version 2, not 1");
  EXPECT_EQ(error(with(3, 0)), "player number 0 outside 1..20");
  EXPECT_EQ(error(with(3, 21)), "player number 21 outside 1..20");
  EXPECT_EQ(error(with(4, 8)), "unknown flags 8");
  EXPECT_EQ(error(with(5, 5)), "role 5 unknown");
  std::vector<std::uint8_t> turned = good; // 31417 = 0x7AB9
  turned[10] = 0xB9, turned[11] = 0x7A;
  EXPECT_NE(error(turned).find("beyond pi"), std::string::npos);
  // A GameController packet on the team's port is no team message.
  EXPECT_EQ(error(gc::encode(gc::GameControlReturnData{})), "size 32 bytes, not 24");
}
