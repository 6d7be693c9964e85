// The team message against bytes worked out by hand from its layout (Libs/Network/TeamMessage.h),
// its round trip within the quantization, its size within the SPL's 128 bytes, and malformed
// messages rejected; version 2's background block (SharedTiles.h) likewise, and version 1 still read.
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
  const std::vector<std::uint8_t> expected = {'T', 'S', 2, 4,   0b011, 3,    0x2E, 0xFB, 0xF4, 0x01, 0xE8, 0x86,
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
  EXPECT_EQ(error(std::vector<std::uint8_t>(good.begin(), good.end() - 1)), "size 23 bytes, not 24..128");
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_EQ(error(longer), "size 25 bytes without a background block, not 24");
  EXPECT_EQ(error(std::vector<std::uint8_t>(129, 0)), "size 129 bytes, not 24..128");
  auto with = [&](std::size_t at, std::uint8_t value)
  {
    std::vector<std::uint8_t> bytes = good;
    bytes[at] = value;
    return bytes;
  };
  EXPECT_EQ(error(with(1, 'X')), "magic is not TS");
  EXPECT_EQ(error(with(2, 3)), "version 3, not 1 or 2");
  EXPECT_EQ(error(with(2, 0)), "version 0, not 1 or 2");
  EXPECT_EQ(error(with(3, 0)), "player number 0 outside 1..20");
  EXPECT_EQ(error(with(3, 21)), "player number 21 outside 1..20");
  EXPECT_EQ(error(with(4, 16)), "unknown flags 16");
  EXPECT_EQ(error(with(4, 8)), "background block of 0 bytes, shorter than its header");
  EXPECT_EQ(error(with(5, 5)), "role 5 unknown");
  std::vector<std::uint8_t> turned = good; // 31417 = 0x7AB9
  turned[10] = 0xB9, turned[11] = 0x7A;
  EXPECT_NE(error(turned).find("beyond pi"), std::string::npos);
  // A GameController packet on the team's port is no team message.
  EXPECT_EQ(error(gc::encode(gc::GameControlReturnData{})), "magic is not TS");
}

namespace
{
/** A histogram of the given bins (normalized as given) and pixel count. */
ColourHistogram histogram(std::initializer_list<float> bins, float pixels)
{
  ColourHistogram h;
  std::size_t b = 0;
  for(const float value : bins)
    h.bins[b++] = value;
  h.pixelCount = pixels;
  return h;
}

/** A block of `run` columns from `first` on a wall of one row and 100 columns, tile k's first bin k-th. */
team::SharedTilesBlock block(int first, int run)
{
  team::SharedTilesBlock b;
  b.wallColumns = 100;
  b.wallRows = 1;
  b.firstColumn = first;
  b.runColumns = run;
  for(int k = 0; k < run; ++k)
    b.tiles.push_back({10 + k, histogram({0.25f, 0.25f, 0.25f, 0.25f}, 2500.f)});
  return b;
}
} // namespace

TEST(TeamMessage, AVersionOneMessageIsStillRead)
{
  std::vector<std::uint8_t> old = team::encode(example());
  old[2] = 1;
  const auto out = team::decode(old);
  ASSERT_TRUE(out.value) << out.error;
  EXPECT_EQ(out.value->playerNumber, 4);
  EXPECT_FALSE(out.value->background);
  // Version 1 had no background block: its flag is unknown there.
  old[4] |= 8;
  EXPECT_EQ(team::decode(old).error, "unknown flags 11");
}

TEST(TeamMessage, TheBackgroundBlockSitsAfterTheTwentyFourBytesAsItsLayoutSays)
{
  team::TeamMessage m = example();
  team::SharedTilesBlock b;
  b.wallColumns = 300; // 0x012C
  b.wallRows = 1;
  b.firstColumn = 258; // 0x0102
  b.runColumns = 2;
  // sqrt(0.25) * 15 = 7.5, rounded 8 (0x88 for two such bins); sqrt(1) * 15 = 15; sqrt(2500) = 50.
  b.tiles = {{7, histogram({0.25f, 0.25f, 0.25f, 0.25f}, 2500.f)}, {300, histogram({1.f}, 1e6f)}};
  m.background = b;
  const std::vector<std::uint8_t> bytes = team::encode(m);
  ASSERT_EQ(bytes.size(), 24u + 6u + 2u * 9u);
  EXPECT_EQ(bytes[4], 0b1011) << "pose valid, ball seen, block follows";
  const std::vector<std::uint8_t> expected = {0x2C, 0x01, 1, 0x02, 0x01, 2,    7, 50, 0x88, 0x88, 0, 0,
                                              0,    0,    0, 255,  255,  0x0F, 0, 0,  0,    0,    0, 0};
  for(std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(static_cast<int>(bytes[24 + i]), static_cast<int>(expected[i])) << "at offset " << 24 + i;
}

TEST(TeamMessage, ABackgroundBlockMakesTheRoundTripWithinItsQuantization)
{
  team::TeamMessage m = example();
  team::SharedTilesBlock b = block(95, 10); // wraps round the ring
  // Uneven bins: each root off by at most 1/30, the bins renormalized after.
  b.tiles[3].histogram = histogram({0.5f, 0.3f, 0.1f, 0.05f, 0.05f}, 400.f);
  m.background = b;
  const std::vector<std::uint8_t> bytes = team::encode(m);
  EXPECT_EQ(bytes.size(), 24u + 6u + 10u * 9u);
  EXPECT_LE(bytes.size(), gc::teamMessageMaxSize);
  const auto out = team::decode(bytes);
  ASSERT_TRUE(out.value) << out.error;
  ASSERT_TRUE(out.value->background);
  const team::SharedTilesBlock& got = *out.value->background;
  EXPECT_EQ(got.wallColumns, 100);
  EXPECT_EQ(got.wallRows, 1);
  EXPECT_EQ(got.firstColumn, 95);
  EXPECT_EQ(got.runColumns, 10);
  ASSERT_EQ(got.tiles.size(), 10u);
  EXPECT_EQ(got.tiles[0].timesSeen, 10);
  EXPECT_EQ(got.tiles[9].timesSeen, 19);
  for(std::size_t bin = 0; bin < 4; ++bin)
    EXPECT_FLOAT_EQ(got.tiles[0].histogram.bins[bin], 0.25f);
  EXPECT_FLOAT_EQ(got.tiles[0].histogram.pixelCount, 2500.f);
  // Roots 10.61, 8.22, 4.74, 3.35, 3.35 round to 11, 8, 5, 3, 3: squares 121, 64, 25, 9, 9 of 228.
  const ColourHistogram& uneven = got.tiles[3].histogram;
  EXPECT_NEAR(uneven.bins[0], 121.f / 228.f, 1e-6f);
  EXPECT_NEAR(uneven.bins[1], 64.f / 228.f, 1e-6f);
  EXPECT_NEAR(uneven.bins[2], 25.f / 228.f, 1e-6f);
  EXPECT_NEAR(uneven.bins[4], 9.f / 228.f, 1e-6f);
  EXPECT_FLOAT_EQ(uneven.pixelCount, 400.f);
}

TEST(TeamMessage, TenTilesFitTheSplsPayloadAndElevenAreRejected)
{
  EXPECT_EQ(team::columnsFitting(team::maxBlockSize, 1), 10); // (128 - 24 - 6) / 9
  EXPECT_EQ(team::columnsFitting(team::maxBlockSize, 2), 5);
  EXPECT_EQ(team::columnsFitting(team::maxBlockSize, 11), 0);
  team::TeamMessage m = example();
  m.background = block(0, 11); // 24 + 6 + 99 = 129 bytes
  EXPECT_EQ(team::decode(team::encode(m)).error, "size 129 bytes, not 24..128");
}

TEST(TeamMessage, AMalformedBackgroundBlockIsRejectedWithTheReason)
{
  team::TeamMessage m = example();
  m.background = block(3, 2);
  const std::vector<std::uint8_t> good = team::encode(m);
  auto with = [&](std::size_t at, std::uint8_t value)
  {
    std::vector<std::uint8_t> bytes = good;
    bytes[24 + at] = value;
    return team::decode(bytes).error;
  };
  EXPECT_EQ(with(2, 0), "background block of a 0 x 100 wall (rows 1..8, columns >= 1)");
  EXPECT_EQ(with(3, 100), "background run of 2 columns from column 100 on a wall of 100");
  EXPECT_EQ(with(5, 0), "background run of 0 columns from column 3 on a wall of 100");
  EXPECT_EQ(with(5, 3), "background block of 24 bytes, not 33 for 3 tiles");
  std::vector<std::uint8_t> cut = good;
  cut.pop_back();
  EXPECT_EQ(team::decode(cut).error, "background block of 23 bytes, not 24 for 2 tiles");
}
