#include "src/comm/neighbor_grid.h"

#include <algorithm>
#include <cmath>

namespace swarmsense {

int64_t NeighborGrid::CellOf(double coordinate) const {
  return static_cast<int64_t>(std::floor(coordinate / cell_size_));
}

int64_t NeighborGrid::KeyOf(int64_t cx, int64_t cy) {
  // cy offset into [0, 2^32): keys grow with cy inside the row of cx
  return (cx << 32) + (cy + (int64_t{1} << 31));
}

void NeighborGrid::Build(std::span<const Vec2> positions) {
  positions_.assign(positions.begin(), positions.end());
  entries_.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i)
    entries_[i] = {KeyOf(CellOf(positions[i].x()), CellOf(positions[i].y())), static_cast<int>(i),
                   positions[i]};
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
  const double radius2 = radius * radius;
  // the cells the disc's bounding square touches (padded far beyond rounding), within the
  // 3 x 3 block around the point's cell
  const double pad = radius + 1e-9 * (radius + std::fabs(p.x()) + std::fabs(p.y()));
  const int64_t cx = CellOf(p.x()), cy = CellOf(p.y());
  const int64_t x0 = std::max(cx - 1, CellOf(p.x() - pad)),
                x1 = std::min(cx + 1, CellOf(p.x() + pad));
  const int64_t y0 = std::max(cy - 1, CellOf(p.y() - pad)),
                y1 = std::min(cy + 1, CellOf(p.y() + pad));
  for (int64_t x = x0; x <= x1; ++x) {
    // one row of cells: one range of keys
    const int64_t first = KeyOf(x, y0), last = KeyOf(x, y1);
    auto it = std::lower_bound(entries_.begin(), entries_.end(), first,
                               [](const Entry& e, int64_t k) { return e.key < k; });
    for (; it != entries_.end() && it->key <= last; ++it)
      if ((it->position - p).squaredNorm() <= radius2) out->push_back(it->index);
  }
  if (sorted) std::sort(out->begin(), out->end());
}

}  // namespace swarmsense
