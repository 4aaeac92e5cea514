// What can go wrong with situated messages (the `faults.communication` keys): a message lost
// on its way to one receiver, a range that varies from message to message, a late delivery.
#pragma once

namespace swarmsense {

struct ChannelFaults {
  double loss = 0;      // probability that one receiver does not get one message
  double range_sd = 0;  // m, sd of the sender's range, drawn anew for every message it posts
  int delay = 0;        // extra control steps before delivery (0: at the next step, as always)

  bool Any() const { return loss > 0 || range_sd > 0 || delay > 0; }
};

}  // namespace swarmsense
