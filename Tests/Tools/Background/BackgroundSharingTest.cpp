// The background shared in a team (Tools/Background/BackgroundSharing.h) on models built by
// hand: which run a robot teaches next, and which taught tiles a robot takes (a confident
// teacher's into its unlearned tiles, its own learned ones kept, an unsure teacher's, another
// wall's and a mirrored ring's refused), with the mean worked out by hand.
#include "Tools/Background/BackgroundSharing.h"

#include <gtest/gtest.h>

using namespace tessera;

namespace
{
ColourHistogram pure(std::size_t bin, float pixels = 100.f)
{
  ColourHistogram h;
  h.bins[bin] = 1.f;
  h.pixelCount = pixels;
  return h;
}

/** One row of `columns` tiles; tile c learned (seen 8 times) as a pure histogram of bin c % 14 where `learned`. */
BackgroundModel model(int columns, const std::vector<int>& learned)
{
  BackgroundModel m;
  m.rows = 1;
  m.columns = columns;
  m.tiles.resize(static_cast<std::size_t>(columns));
  for(const int c : learned)
  {
    LearnedTile& tile = m.tiles[static_cast<std::size_t>(c)];
    tile.histogram = pure(static_cast<std::size_t>(c % 14));
    tile.timesSeen = 8;
    tile.learned = true;
  }
  return m;
}

SharedTile taught(int teacher, int column, const ColourHistogram& histogram, float sideConfidence = 0.99f,
                  int timesSeen = 20, int columns = 8)
{
  return {teacher, 1, columns, 0, column, timesSeen, histogram, sideConfidence};
}
} // namespace

TEST(BackgroundSharing, TeachingRunsGoRoundTheRingFromTheNextLearnedColumn)
{
  // 30 columns, learned 4..6 and 20; a block of 6 + 3 * 9 = 33 bytes holds three columns.
  const BackgroundModel m = model(30, {4, 5, 6, 20});
  int next = 0;
  auto run = nextTeachingRun(m, next, 33);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->firstColumn, 4);
  EXPECT_EQ(run->runColumns, 3);
  EXPECT_EQ(run->wallColumns, 30);
  ASSERT_EQ(run->tiles.size(), 3u);
  EXPECT_EQ(run->tiles[0].timesSeen, 8);
  EXPECT_FLOAT_EQ(run->tiles[2].histogram.bins[6], 1.f);
  EXPECT_EQ(next, 7);
  run = nextTeachingRun(m, next, 33);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->firstColumn, 20);
  // 21 and 22 were not learned: sent as such (0 times), so a receiver takes nothing there.
  EXPECT_EQ(run->tiles[1].timesSeen, 0);
  EXPECT_EQ(next, 23);
  run = nextTeachingRun(m, next, 33); // round the ring, back to 4
  ASSERT_TRUE(run);
  EXPECT_EQ(run->firstColumn, 4);
  // Nothing learned, or no room for a column: nothing to teach.
  int other = 0;
  EXPECT_FALSE(nextTeachingRun(model(30, {}), other, 33));
  EXPECT_FALSE(nextTeachingRun(m, other, 14));
}

TEST(BackgroundSharing, AConfidentTeachersTileIsTakenIntoAnUnlearnedOneByObservations)
{
  BackgroundModel m = model(8, {0});
  // Tile 3 seen twice by this robot (bin 1); the teacher saw it 6 times (bin 2).
  m.tiles[3].histogram = pure(1, 80.f);
  m.tiles[3].timesSeen = 2;
  SharedBackground shared;
  shared.tiles = {taught(2, 3, pure(2, 200.f), 0.99f, 6), taught(2, 5, pure(4, 50.f))};
  const TakenTiles count = takeSharedTiles(m, shared, {0.95f, 5}, 12.5);
  EXPECT_EQ(count.taken, 2);
  EXPECT_EQ(count.kept, 0);
  EXPECT_EQ(count.refused, 0);
  // 2 of its own to 6 of the teacher's: bins 2/8 and 6/8, pixels 80 + 0.75 * (200 - 80) = 170.
  const LearnedTile& mixed = m.tiles[3];
  EXPECT_TRUE(mixed.learned);
  EXPECT_FLOAT_EQ(mixed.histogram.bins[1], 0.25f);
  EXPECT_FLOAT_EQ(mixed.histogram.bins[2], 0.75f);
  EXPECT_FLOAT_EQ(mixed.histogram.pixelCount, 170.f);
  EXPECT_EQ(mixed.timesSeen, 5) << "as many as learnedAfter: its own sight soon outweighs the teacher's";
  EXPECT_DOUBLE_EQ(mixed.lastSeen, 12.5);
  // Never seen here: the teacher's tile as it is.
  EXPECT_FLOAT_EQ(m.tiles[5].histogram.bins[4], 1.f);
  EXPECT_FLOAT_EQ(m.tiles[5].histogram.pixelCount, 50.f);
  EXPECT_TRUE(m.tiles[5].learned);
}

TEST(BackgroundSharing, AnUnsureTeachersTileIsNotTakenNorOneItHadNotLearned)
{
  BackgroundModel m = model(8, {});
  SharedBackground shared;
  shared.tiles = {taught(3, 2, pure(5), 0.94f), taught(3, 4, pure(5), 0.99f, 0)};
  const TakenTiles count = takeSharedTiles(m, shared, {0.95f, 5}, 1.0);
  EXPECT_EQ(count.taken, 0);
  EXPECT_EQ(count.refused, 2);
  EXPECT_EQ(m.learnedCount(), 0);
  EXPECT_FLOAT_EQ(m.tiles[2].histogram.pixelCount, 0.f);
}

TEST(BackgroundSharing, WhatTheRobotLearnedItselfIsKept)
{
  BackgroundModel m = model(8, {1});
  SharedBackground shared;
  shared.tiles = {taught(2, 1, pure(9))};
  const TakenTiles count = takeSharedTiles(m, shared, {0.95f, 5}, 1.0);
  EXPECT_EQ(count.kept, 1);
  EXPECT_FLOAT_EQ(m.tiles[1].histogram.bins[1], 1.f);
  EXPECT_EQ(m.tiles[1].timesSeen, 8);
}

TEST(BackgroundSharing, ATileOfAnotherWallIsRefused)
{
  BackgroundModel m = model(8, {});
  SharedBackground shared;
  shared.tiles = {taught(2, 1, pure(9), 0.99f, 20, 10), taught(2, 9, pure(9), 0.99f, 20, 8)};
  EXPECT_EQ(takeSharedTiles(m, shared, {0.95f, 5}, 1.0).refused, 2);
  EXPECT_EQ(m.learnedCount(), 0);
}

TEST(BackgroundSharing, ARingThatFitsTheOwnOneMirroredIsRefusedAltogether)
{
  // This robot learned 0..3 (bins 0..3); 8 columns, so column c's mirror image is c + 4.
  BackgroundModel m = model(8, {0, 1, 2, 3, 4, 5});
  // Teacher 2 says column 4 looks like our 0 and column 5 like our 1: its ring is ours turned by
  // half a turn (it learned the wrong side). Its column 6 would fill an unlearned tile: refused too.
  // Teacher 3 agrees with us where we compare: its column 6 is taken.
  SharedBackground shared;
  shared.tiles = {taught(2, 4, pure(0)), taught(2, 5, pure(1)), taught(2, 6, pure(2)),
                  taught(3, 4, pure(4)), taught(3, 5, pure(5)), taught(3, 6, pure(6))};
  const TakenTiles count = takeSharedTiles(m, shared, {0.95f, 5}, 1.0);
  EXPECT_EQ(count.refused, 3);
  EXPECT_EQ(count.kept, 2);
  EXPECT_EQ(count.taken, 1);
  EXPECT_FLOAT_EQ(m.tiles[6].histogram.bins[6], 1.f);
  EXPECT_FALSE(m.tiles[7].learned);
}
