#include "src/comm/situated_channel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/core/rng.h"

namespace swarmsense {
namespace {

TEST(NeighborGrid, FindsExactlyThoseWithinRadius) {
  // a random swarm on a large plane, negative coordinates included, against brute force
  Rng rng(3);
  std::vector<Vec2> points;
  for (int i = 0; i < 300; ++i) points.emplace_back(rng.Uniform(-40, 40), rng.Uniform(-40, 40));
  NeighborGrid grid(3.0);
  grid.Build(points);
  std::vector<int> found;
  for (int i = 0; i < 300; ++i) {
    grid.Neighbors(i, 3.0, &found);
    std::vector<int> expected;
    for (int j = 0; j < 300; ++j)
      if (j != i && (points[j] - points[i]).norm() <= 3.0) expected.push_back(j);
    ASSERT_EQ(found, expected) << "robot " << i;
  }
}

TEST(NeighborGrid, NearAPointThatIsNoRobot) {
  // robots at 0.4 m and 0.6 m from (1, 1), and one at 0.5 m exactly
  const std::vector<Vec2> points = {Vec2(1.4, 1), Vec2(1, 0.4), Vec2(0.5, 1), Vec2(-3, -3)};
  NeighborGrid grid(0.5);
  grid.Build(points);
  std::vector<int> found;
  grid.Near(Vec2(1, 1), 0.5, &found);
  EXPECT_EQ(found, (std::vector<int>{0, 2}));
}

TEST(SituatedChannel, RangeIsSharp) {
  // sender at the origin; receivers at 2.99 m and 3.01 m
  SituatedChannel<int> channel(3, 3.0);
  const std::vector<Pose2> poses = {{0, 0, 0}, {2.99, 0, 0}, {0, 3.01, 0}};
  channel.Post(0, poses[0], 42);
  channel.Deliver(poses);
  ASSERT_EQ(channel.Inbox(1).size(), 1u);
  EXPECT_EQ(channel.Inbox(1)[0].payload, 42);
  EXPECT_EQ(channel.Inbox(1)[0].sender, 0);
  EXPECT_TRUE(channel.Inbox(2).empty());
  EXPECT_TRUE(channel.Inbox(0).empty());  // never to itself
}

TEST(SituatedChannel, RelativePoseInARotatedReceiverFrame) {
  // receiver at (1, 1) facing +y (90 deg); sender at (1, 3) facing +x (0 deg):
  // 2 m straight ahead of the receiver, heading -90 deg relative to it
  SituatedChannel<int> channel(2, 3.0);
  const std::vector<Pose2> poses = {{1, 3, 0}, {1, 1, M_PI / 2}};
  channel.Post(0, poses[0], 7);
  channel.Deliver(poses);
  ASSERT_EQ(channel.Inbox(1).size(), 1u);
  const Received<int>& m = channel.Inbox(1)[0];
  EXPECT_NEAR(m.sender_position.x(), 2.0, 1e-12);
  EXPECT_NEAR(m.sender_position.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.sender_heading, -M_PI / 2, 1e-12);
  EXPECT_NEAR(m.distance, 2.0, 1e-12);
}

TEST(SituatedChannel, DeliversOnceInSenderOrder) {
  // three senders around one receiver; the inbox lists them by index; the next delivery is
  // empty unless someone posts again
  SituatedChannel<int> channel(4, 3.0);
  const std::vector<Pose2> poses = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 0, 0}};
  for (int s : {2, 0, 1}) channel.Post(s, poses[s], 10 * s);
  channel.Deliver(poses);
  ASSERT_EQ(channel.Inbox(3).size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(channel.Inbox(3)[k].sender, k);
  channel.Deliver(poses);
  EXPECT_TRUE(channel.Inbox(3).empty());
}

}  // namespace
}  // namespace swarmsense
