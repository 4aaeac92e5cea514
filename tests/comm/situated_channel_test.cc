#include "src/comm/situated_channel.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(NeighborGrid, SmallRadiusInLargeCellsAndAnyOrder) {
  // 0.5 m queries in 3 m cells (the preys' robot sensors on the predators' grid), around
  // points on cell borders too (x = 3 and y = -3 exactly), against brute force; unsorted, the
  // same set
  Rng rng(5);
  std::vector<Vec2> points;
  for (int i = 0; i < 400; ++i) points.emplace_back(rng.Uniform(-10, 10), rng.Uniform(-10, 10));
  points.emplace_back(3.0, -3.0);
  points.emplace_back(3.0, -2.6);  // 0.4 m from the one before, across nothing but y
  NeighborGrid grid(3.0);
  grid.Build(points);
  std::vector<int> found, unsorted;
  for (size_t q = 0; q < points.size(); ++q) {
    const Vec2 centre = points[q];
    grid.Near(centre, 0.5, &found);
    grid.Near(centre, 0.5, &unsorted, false);
    std::vector<int> expected;
    for (size_t j = 0; j < points.size(); ++j)
      if ((points[j] - centre).squaredNorm() <= 0.25) expected.push_back(static_cast<int>(j));
    ASSERT_EQ(found, expected) << "query " << q;
    std::sort(unsorted.begin(), unsorted.end());
    ASSERT_EQ(unsorted, expected) << "query " << q;
  }
  // the border point finds its neighbour 0.4 m away, and itself
  grid.Neighbors(400, 0.5, &found);
  EXPECT_TRUE(std::find(found.begin(), found.end(), 401) != found.end());
  grid.Near(Vec2(3.0, -3.0), 0.5, &found);
  EXPECT_TRUE(std::find(found.begin(), found.end(), 400) != found.end());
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

// Faults (src/comm/channel_faults.h): three robots in a row, 1 m apart, range 3 m.
std::vector<Pose2> Row() { return {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}; }

TEST(SituatedChannelFaults, LossOneDeliversNothingLossZeroEverything) {
  for (double loss : {0.0, 1.0}) {
    SituatedChannel<int> channel(3, 3.0);
    ChannelFaults faults;
    faults.loss = loss;
    channel.SetFaults(faults, 5);
    for (int s = 0; s < 3; ++s) channel.Post(s, Row()[s], s);
    channel.Deliver(Row());
    for (int r = 0; r < 3; ++r) EXPECT_EQ(channel.Inbox(r).size(), loss == 0 ? 2u : 0u) << loss;
  }
}

TEST(SituatedChannelFaults, HalfLossLosesAboutHalf) {
  // 2000 steps x 6 sender-receiver pairs = 12000 messages, half lost: 6000 +- 3 sd (165)
  SituatedChannel<int> channel(3, 3.0);
  ChannelFaults faults;
  faults.loss = 0.5;
  channel.SetFaults(faults, 5);
  int received = 0;
  for (int t = 0; t < 2000; ++t) {
    for (int s = 0; s < 3; ++s) channel.Post(s, Row()[s], s);
    channel.Deliver(Row());
    for (int r = 0; r < 3; ++r) received += static_cast<int>(channel.Inbox(r).size());
  }
  EXPECT_NEAR(received, 6000, 165);
}

TEST(SituatedChannelFaults, DelayOneDeliversStepTsMessageOneStepLater) {
  // each step: Deliver (start of step t), then robot 0 posts t. Without delay robot 1 reads
  // t - 1 at step t; with delay 1 it reads t - 2
  for (int delay : {0, 1}) {
    SituatedChannel<int> channel(2, 3.0);
    ChannelFaults faults;
    faults.delay = delay;
    channel.SetFaults(faults, 1);
    const std::vector<Pose2> poses = {{0, 0, 0}, {1, 0, 0}};
    for (int t = 0; t < 6; ++t) {
      channel.Deliver(poses);
      const int sent = t - 1 - delay;  // the step whose message arrives now
      if (sent < 0) {
        EXPECT_TRUE(channel.Inbox(1).empty()) << "delay " << delay << " step " << t;
      } else {
        ASSERT_EQ(channel.Inbox(1).size(), 1u) << "delay " << delay << " step " << t;
        EXPECT_EQ(channel.Inbox(1)[0].payload, sent);
      }
      channel.Post(0, poses[0], t);
    }
  }
}

TEST(SituatedChannelFaults, DelayedMessageCarriesThePoseItWasSentFrom) {
  // posted at x = 0, delivered two steps later when the sender is at x = 5: the receiver at
  // x = 1 sees it 1 m behind (-1, 0), where it was sent from
  SituatedChannel<int> channel(2, 3.0);
  ChannelFaults faults;
  faults.delay = 1;
  channel.SetFaults(faults, 1);
  channel.Deliver(std::vector<Pose2>{{0, 0, 0}, {1, 0, 0}});
  channel.Post(0, {0, 0, 0}, 9);
  channel.Deliver(std::vector<Pose2>{{3, 0, 0}, {1, 0, 0}});
  EXPECT_TRUE(channel.Inbox(1).empty());
  channel.Deliver(std::vector<Pose2>{{5, 0, 0}, {1, 0, 0}});
  ASSERT_EQ(channel.Inbox(1).size(), 1u);
  EXPECT_NEAR(channel.Inbox(1)[0].sender_position.x(), -1, 1e-12);
  EXPECT_NEAR(channel.Inbox(1)[0].distance, 1, 1e-12);
}

TEST(SituatedChannelFaults, MutedRobotNeitherSendsNorReceives) {
  SituatedChannel<int> channel(3, 3.0);
  channel.SetMuted(1, true);
  for (int s = 0; s < 3; ++s) channel.Post(s, Row()[s], s);
  channel.Deliver(Row());
  EXPECT_TRUE(channel.Inbox(1).empty());
  ASSERT_EQ(channel.Inbox(0).size(), 1u);  // only robot 2's
  EXPECT_EQ(channel.Inbox(0)[0].sender, 2);
  ASSERT_EQ(channel.Inbox(2).size(), 1u);
  EXPECT_EQ(channel.Inbox(2)[0].sender, 0);
}

TEST(SituatedChannelFaults, RangeJitterReachesSometimesFurtherSometimesLess) {
  // receiver at 3.2 m, range 3 m, sd 0.5 m: P(range + N(0, 0.5) >= 3.2) = P(Z >= 0.4) = 0.345;
  // over 4000 messages 1379 +- 3 sd (90); without jitter never
  SituatedChannel<int> channel(2, 3.0);
  ChannelFaults faults;
  faults.range_sd = 0.5;
  channel.SetFaults(faults, 3);
  const std::vector<Pose2> poses = {{0, 0, 0}, {3.2, 0, 0}};
  int received = 0;
  for (int t = 0; t < 4000; ++t) {
    channel.Post(0, poses[0], t);
    channel.Deliver(poses);
    received += static_cast<int>(channel.Inbox(1).size());
  }
  EXPECT_NEAR(received, 1379, 90);
}

TEST(SituatedChannelFaults, SameSeedSameLosses) {
  std::vector<int> first, second;
  for (std::vector<int>* out : {&first, &second}) {
    SituatedChannel<int> channel(3, 3.0);
    ChannelFaults faults;
    faults.loss = 0.3;
    channel.SetFaults(faults, 77);
    for (int t = 0; t < 50; ++t) {
      for (int s = 0; s < 3; ++s) channel.Post(s, Row()[s], t);
      channel.Deliver(Row());
      for (int r = 0; r < 3; ++r) out->push_back(static_cast<int>(channel.Inbox(r).size()));
    }
  }
  EXPECT_EQ(first, second);
}

}  // namespace
}  // namespace swarmsense
