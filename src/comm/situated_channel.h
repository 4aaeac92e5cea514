// Situated communication: a robot broadcasts; every robot within range receives the message
// together with where the sender was, relative to itself.
//
// Timing: messages posted during step t are delivered by Deliver() at the start of step t+1's
// sensing; the range test and the relative pose use the sender's pose when it posted and the
// receiver's pose at delivery. Inboxes list messages by increasing sender index, so what a
// receiver computes from them does not depend on thread or insertion order.
//
// Faults (SetFaults, SetMuted; none by default): with `delay` k, what was posted during step
// t is delivered at step t + 1 + k (the sender's pose when it posted, the receiver's at
// delivery); with `range_sd`, each message posted reaches max(0, range + N(0, range_sd)), at
// most range + 4 range_sd; with `loss`, each receiver in reach misses it with that
// probability; a muted robot posts nothing and receives nothing. Draws come from the
// channel's own stream, senders in increasing order, then receivers in increasing order.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "src/comm/channel_faults.h"
#include "src/comm/neighbor_grid.h"
#include "src/core/pose2.h"
#include "src/core/rng.h"

namespace swarmsense {

// A received message: the payload and the sender as the receiver perceives it.
template <typename Payload>
struct Received {
  int sender = -1;
  Vec2 sender_position = Vec2::Zero();  // m, in the receiver's frame (x ahead, y left)
  double sender_heading = 0;            // rad, sender's heading minus the receiver's, wrapped
  double distance = 0;                  // m
  Payload payload{};
};

template <typename Payload>
class SituatedChannel {
 private:
  // What the robots posted during one step.
  struct Slot {
    std::vector<Payload> outbox;
    std::vector<bool> has_message;
    std::vector<Pose2> sender_pose;
    std::vector<double> reach;  // m, each message's range (with range_sd)
  };
  static void ClearSlot(Slot& slot, int robots) {
    slot.outbox.assign(robots, {});
    slot.has_message.assign(robots, false);
    slot.sender_pose.assign(robots, Pose2{});
    slot.reach.assign(robots, 0.0);
  }

 public:
  // `robots` robots, messages reach `range` metres.
  SituatedChannel(int robots = 0, double range = 1.0) { Reset(robots, range); }

  // Empties every outbox and inbox; no faults.
  void Reset(int robots, double range) {
    range_ = range;
    grid_ = NeighborGrid(range);
    faults_ = ChannelFaults{};
    slots_.assign(1, Slot{});
    post_slot_ = 0;
    ClearSlot(slots_[0], robots);
    muted_.assign(robots, 0);
    inbox_.assign(robots, {});
  }

  // Turns `faults` on (after Reset), drawing from a stream seeded with `seed`.
  void SetFaults(const ChannelFaults& faults, uint64_t seed) {
    const int robots = static_cast<int>(inbox_.size());
    faults_ = faults;
    rng_ = Rng(seed);
    grid_ = NeighborGrid(range_ + 4 * faults.range_sd);
    slots_.assign(faults.delay + 1, Slot{});
    for (Slot& slot : slots_) ClearSlot(slot, robots);
    post_slot_ = faults.delay;  // the first delivery finds the other slots empty
  }

  // A muted robot posts nothing and receives nothing until unmuted.
  void SetMuted(int robot, bool muted) { muted_[robot] = muted ? 1 : 0; }

  // Robot `sender` at `pose` broadcasts `payload` this step (one message per robot per step).
  void Post(int sender, const Pose2& pose, const Payload& payload) {
    if (muted_[sender]) return;
    Slot& slot = slots_[post_slot_];
    slot.outbox[sender] = payload;
    slot.sender_pose[sender] = pose;
    slot.has_message[sender] = true;
    if (faults_.range_sd > 0)
      slot.reach[sender] =
          std::clamp(range_ + rng_.Normal() * faults_.range_sd, 0.0, range_ + 4 * faults_.range_sd);
  }

  // Delivers the posted messages to every robot within range of its sender; `poses` are the
  // receivers' poses now. Clears the outboxes.
  void Deliver(std::span<const Pose2> poses) {
    const int n = static_cast<int>(poses.size());
    for (auto& inbox : inbox_) inbox.clear();
    // the oldest slot is delivered now, then becomes this step's outbox
    post_slot_ = (post_slot_ + 1) % static_cast<int>(slots_.size());
    Slot& slot = slots_[post_slot_];
    const std::vector<Pose2>& sender_pose_ = slot.sender_pose;
    // receivers near each sender: the grid holds senders' positions followed by receivers'
    points_.clear();
    for (int i = 0; i < n; ++i) points_.push_back(sender_pose_[i].position());
    for (int i = 0; i < n; ++i) points_.push_back(poses[i].position());
    grid_.Build(points_);
    // each receiver's rotation, once
    receiver_cos_.resize(n);
    receiver_sin_.resize(n);
    for (int r = 0; r < n; ++r)
      receiver_cos_[r] = std::cos(poses[r].heading), receiver_sin_[r] = std::sin(poses[r].heading);
    for (int s = 0; s < n; ++s) {
      if (!slot.has_message[s]) continue;
      grid_.Neighbors(s, faults_.range_sd > 0 ? slot.reach[s] : range_, &near_);
      for (int j : near_) {
        const int r = j - n;  // only receivers, never the sender itself
        if (r < 0 || r == s || muted_[r]) continue;
        if (faults_.loss > 0 && rng_.Uniform() < faults_.loss) continue;
        inbox_[r].push_back(Perceive(slot, s, poses[r], receiver_cos_[r], receiver_sin_[r]));
      }
    }
    // senders were visited in increasing order: inboxes are already sorted by sender
    std::fill(slot.has_message.begin(), slot.has_message.end(), false);
  }

  // What robot `receiver` got at the last delivery.
  std::span<const Received<Payload>> Inbox(int receiver) const { return inbox_[receiver]; }
  double range() const { return range_; }

 private:
  // The message of `sender` as `receiver` (cos and sin of its heading c, s) perceives it.
  Received<Payload> Perceive(const Slot& slot, int sender, const Pose2& receiver, double c,
                             double s) const {
    const Pose2& from = slot.sender_pose[sender];
    const Vec2 offset = from.position() - receiver.position();
    Received<Payload> message;
    message.sender = sender;
    message.sender_position =
        Vec2(c * offset.x() + s * offset.y(), -s * offset.x() + c * offset.y());
    message.sender_heading = WrapAngle(from.heading - receiver.heading);
    message.distance = offset.norm();
    message.payload = slot.outbox[sender];
    return message;
  }

  double range_ = 1.0;
  NeighborGrid grid_;
  ChannelFaults faults_;
  Rng rng_{0};
  std::vector<Slot> slots_;  // delay + 1 steps of posts, a ring
  int post_slot_ = 0;        // the slot this step's posts go to
  std::vector<char> muted_;
  std::vector<std::vector<Received<Payload>>> inbox_;
  // scratch of Deliver, kept between steps (no allocation per step)
  std::vector<Vec2> points_;
  std::vector<double> receiver_cos_, receiver_sin_;
  std::vector<int> near_;
};

}  // namespace swarmsense
