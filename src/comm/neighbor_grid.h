// Neighbour search on the plane with a uniform grid: who is within `radius` of robot i?
//
// Build() bins n positions into square cells of side `cell_size` (>= the query radius) in
// O(n log n); a query looks only at the cells that the query disc's bounding square touches
// (at most 3 x 3, one key range per row of cells, so three binary searches at most), so a swarm
// of n robots costs O(n k) for k neighbours each instead of O(n^2). Works on an unbounded plane
// (cells are sorted keys, not a fixed array). Neighbours come in increasing index order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "src/core/pose2.h"

namespace swarmsense {

class NeighborGrid {
 public:
  explicit NeighborGrid(double cell_size = 1.0) : cell_size_(cell_size) {}

  // Bins `positions` (m, world); keeps a copy.
  void Build(std::span<const Vec2> positions);
  // Indices j != i with |p_j - p_i| <= radius, in increasing order (in cell order when not
  // `sorted`: for a caller whose result does not depend on the order); radius <= cell_size.
  void Neighbors(int i, double radius, std::vector<int>* out, bool sorted = true) const;
  // Indices j with |p_j - point| <= radius, in increasing order (cell order when not
  // `sorted`); radius <= cell_size.
  void Near(const Vec2& point, double radius, std::vector<int>* out, bool sorted = true) const;

  double cell_size() const { return cell_size_; }

 private:
  struct Entry {
    int64_t key;  // cell key, then index: a total order
    int index;
    Vec2 position;  // m, world: the scan reads it in entry order
  };
  // Row-major cell key, increasing in cy within a row of cells (cells within +-2^31 of the
  // origin), so that a row's consecutive cells are one range of keys.
  static int64_t KeyOf(int64_t cx, int64_t cy);
  int64_t CellOf(double coordinate) const;
  double cell_size_;
  std::vector<Vec2> positions_;
  std::vector<Entry> entries_;  // sorted by (key, index)
};

}  // namespace swarmsense
