#include "src/comm/neighbor_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmsense {

int64_t NeighborGrid::CellOf(double coordinate) const {
  return static_cast<int64_t>(std::floor(coordinate / cell_size_));
}

int64_t NeighborGrid::KeyOf(int64_t cx, int64_t cy) const {
  // cells within +-2^31 of the origin map to distinct keys
  return (cx << 32) ^ (cy & 0xffffffffLL);
}

void NeighborGrid::Build(std::span<const Vec2> positions) {
  positions_.assign(positions.begin(), positions.end());
  entries_.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i)
    entries_[i] = {KeyOf(CellOf(positions[i].x()), CellOf(positions[i].y())), static_cast<int>(i)};
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.index < b.index;
  });
}

void NeighborGrid::Neighbors(int i, double radius, std::vector<int>* out, bool sorted) const {
  Near(positions_[i], radius, out, sorted);
  std::erase(*out, i);
}

void NeighborGrid::Near(const Vec2& p, double radius, std::vector<int>* out, bool sorted) const {
  out->clear();
  const int64_t cx = CellOf(p.x()), cy = CellOf(p.y());
  // the 3 x 3 block of cells around the robot's cell
  for (int64_t dx = -1; dx <= 1; ++dx)
    for (int64_t dy = -1; dy <= 1; ++dy) {
      const int64_t key = KeyOf(cx + dx, cy + dy);
      auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                                 [](const Entry& e, int64_t k) { return e.key < k; });
      for (; it != entries_.end() && it->key == key; ++it)
        if ((positions_[it->index] - p).squaredNorm() <= radius * radius)
          out->push_back(it->index);
    }
  if (sorted) std::sort(out->begin(), out->end());
}

}  // namespace swarmsense
