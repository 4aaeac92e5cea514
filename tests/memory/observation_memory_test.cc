#include "src/memory/observation_memory.h"

#include <gtest/gtest.h>

namespace swarmsense {
namespace {

TEST(ObservationMemory, AnEntryExpiresExactlyAtUnitsTimesTwentySeconds) {
  // 7 units seen at t = 10 s: kept until 10 + 7 * 20 = 150 s, gone at 150 s
  ObservationMemory memory;
  memory.Remember({3, 10.0, 7, Vec2(1, 2)});
  memory.Expire(149.9, 20.0);
  ASSERT_EQ(memory.entries().size(), 1u);
  memory.Expire(150.0, 20.0);
  EXPECT_TRUE(memory.entries().empty());
}

TEST(ObservationMemory, AnOlderObservationNeverReplacesANewerOne) {
  ObservationMemory memory;
  memory.Remember({3, 50.0, 4, Vec2(1, 2)});
  const Observation older[] = {{3, 40.0, 9, Vec2(5, 5)}, {3, 50.0, 1, Vec2(6, 6)}};
  memory.Merge(older);  // older, and equally old: both ignored
  ASSERT_EQ(memory.entries().size(), 1u);
  EXPECT_EQ(memory.entries()[0].units, 4);
  EXPECT_EQ(memory.entries()[0].position, Vec2(1, 2));
  const Observation newer[] = {{3, 60.0, 2, Vec2(1, 2)}};
  memory.Merge(newer);
  EXPECT_EQ(memory.entries()[0].units, 2);
  EXPECT_EQ(memory.entries()[0].time, 60.0);
}

TEST(ObservationMemory, EntriesOfDifferentObjectsAreKeptSortedById) {
  ObservationMemory memory;
  for (int object : {5, 1, 3}) memory.Remember({object, 1.0, 5, Vec2(object, 0)});
  ASSERT_EQ(memory.entries().size(), 3u);
  EXPECT_EQ(memory.entries()[0].object, 1);
  EXPECT_EQ(memory.entries()[1].object, 3);
  EXPECT_EQ(memory.entries()[2].object, 5);
}

}  // namespace
}  // namespace swarmsense
