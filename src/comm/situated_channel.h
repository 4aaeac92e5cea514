// Situated communication: a robot broadcasts; every robot within range receives the message
// together with where the sender was, relative to itself.
//
// Timing: messages posted during step t are delivered by Deliver() at the start of step t+1's
// sensing; the range test and the relative pose use the sender's pose when it posted and the
// receiver's pose at delivery. Inboxes list messages by increasing sender index, so what a
// receiver computes from them does not depend on thread or insertion order.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "src/comm/neighbor_grid.h"
#include "src/physics/pose2.h"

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
 public:
  // `robots` robots, messages reach `range` metres.
  SituatedChannel(int robots = 0, double range = 1.0) { Reset(robots, range); }

  // Empties every outbox and inbox.
  void Reset(int robots, double range) {
    range_ = range;
    grid_ = NeighborGrid(range);
    outbox_.assign(robots, {});
    has_message_.assign(robots, false);
    sender_pose_.assign(robots, Pose2{});
    inbox_.assign(robots, {});
  }

  // Robot `sender` at `pose` broadcasts `payload` this step (one message per robot per step).
  void Post(int sender, const Pose2& pose, const Payload& payload) {
    outbox_[sender] = payload;
    sender_pose_[sender] = pose;
    has_message_[sender] = true;
  }

  // Delivers the posted messages to every robot within range of its sender; `poses` are the
  // receivers' poses now. Clears the outboxes.
  void Deliver(std::span<const Pose2> poses) {
    const int n = static_cast<int>(poses.size());
    for (auto& inbox : inbox_) inbox.clear();
    // receivers near each sender: the grid holds senders' positions followed by receivers'
    points_.clear();
    for (int i = 0; i < n; ++i) points_.push_back(sender_pose_[i].position());
    for (int i = 0; i < n; ++i) points_.push_back(poses[i].position());
    grid_.Build(points_);
    // each receiver's rotation, once
    receiver_cos_.resize(n);
    receiver_sin_.resize(n);
    for (int r = 0; r < n; ++r) receiver_cos_[r] = std::cos(poses[r].heading), receiver_sin_[r] = std::sin(poses[r].heading);
    for (int s = 0; s < n; ++s) {
      if (!has_message_[s]) continue;
      grid_.Neighbors(s, range_, &near_);
      for (int j : near_) {
        const int r = j - n;  // only receivers, never the sender itself
        if (r < 0 || r == s) continue;
        inbox_[r].push_back(Perceive(s, poses[r], receiver_cos_[r], receiver_sin_[r]));
      }
    }
    // senders were visited in increasing order: inboxes are already sorted by sender
    std::fill(has_message_.begin(), has_message_.end(), false);
  }

  // What robot `receiver` got at the last delivery.
  std::span<const Received<Payload>> Inbox(int receiver) const { return inbox_[receiver]; }
  double range() const { return range_; }

 private:
  // The message of `sender` as `receiver` (cos and sin of its heading c, s) perceives it.
  Received<Payload> Perceive(int sender, const Pose2& receiver, double c, double s) const {
    const Pose2& from = sender_pose_[sender];
    const Vec2 offset = from.position() - receiver.position();
    Received<Payload> message;
    message.sender = sender;
    message.sender_position = Vec2(c * offset.x() + s * offset.y(), -s * offset.x() + c * offset.y());
    message.sender_heading = WrapAngle(from.heading - receiver.heading);
    message.distance = offset.norm();
    message.payload = outbox_[sender];
    return message;
  }

  double range_ = 1.0;
  NeighborGrid grid_;
  std::vector<Payload> outbox_;
  std::vector<bool> has_message_;
  std::vector<Pose2> sender_pose_;
  std::vector<std::vector<Received<Payload>>> inbox_;
  // scratch of Deliver, kept between steps (no allocation per step)
  std::vector<Vec2> points_;
  std::vector<double> receiver_cos_, receiver_sin_;
  std::vector<int> near_;
};

}  // namespace swarmsense
