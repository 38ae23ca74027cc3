#pragma once
// A uniform grid of square cells over the plane, for "who is near here" queries that must not
// look at every item (the comms relay and the encounter detector with 1000 vessels). Items are
// caller-chosen ids, each filed under every cell of an axis-aligned box. A query returns every id
// filed under a cell that the query box touches: a superset of the items within the box, which
// the caller then tests exactly. Cell indices are floor(coordinate / cell), clamped to
// +-kMaxIndex so any finite coordinate has a cell; floor and the clamp are monotone, so an item
// inside the query box is always found, also exactly on a cell boundary.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace forehand::geom {

class UniformGrid {
 public:
  /// An inclusive rectangle of cell indices.
  struct Cells {
    int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    /// Number of cells in the rectangle (as double: a huge box must not overflow).
    double count() const { return (static_cast<double>(x1 - x0) + 1) * (static_cast<double>(y1 - y0) + 1); }
    bool operator==(const Cells&) const = default;
  };

  static constexpr int64_t kMaxIndex = int64_t{1} << 30;

  /// `cell`: side of a cell, metres, > 0 and finite (std::invalid_argument otherwise).
  explicit UniformGrid(double cell) : cell_(cell) {
    if (!(cell > 0 && std::isfinite(cell))) throw std::invalid_argument("UniformGrid: cell side must be > 0 and finite");
  }

  double cell() const { return cell_; }

  /// The cells that the box [xmin, xmax] x [ymin, ymax] touches (xmin <= xmax, ymin <= ymax).
  Cells cells(double xmin, double ymin, double xmax, double ymax) const {
    return {index(xmin), index(ymin), index(xmax), index(ymax)};
  }

  /// Files `id` under every cell of `c` (the caller keeps `c` to erase it again).
  void insert(size_t id, const Cells& c) {
    for (int64_t x = c.x0; x <= c.x1; ++x)
      for (int64_t y = c.y0; y <= c.y1; ++y) items_[key(x, y)].push_back(id);
  }

  /// Removes `id` from every cell of `c`, as given to insert().
  void erase(size_t id, const Cells& c) {
    for (int64_t x = c.x0; x <= c.x1; ++x) {
      for (int64_t y = c.y0; y <= c.y1; ++y) {
        const auto it = items_.find(key(x, y));
        if (it == items_.end()) continue;
        auto& ids = it->second;
        ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
        if (ids.empty()) items_.erase(it);
      }
    }
  }

  void clear() { items_.clear(); }

  /// Calls f(id) for every id filed under a cell of `c`; an id filed under several of them is
  /// reported once per cell.
  template <class F>
  void for_each(const Cells& c, F&& f) const {
    for (int64_t x = c.x0; x <= c.x1; ++x) {
      for (int64_t y = c.y0; y <= c.y1; ++y) {
        const auto it = items_.find(key(x, y));
        if (it == items_.end()) continue;
        for (const size_t id : it->second) f(id);
      }
    }
  }

 private:
  int64_t index(double v) const {
    const double i = std::floor(v / cell_);
    if (!(i > -static_cast<double>(kMaxIndex))) return -kMaxIndex;  // also NaN, which has no place
    if (i > static_cast<double>(kMaxIndex)) return kMaxIndex;
    return static_cast<int64_t>(i);
  }
  // Shifted by kMaxIndex, each index fits in 32 bits, so the pair is one 64-bit key, no collisions.
  static uint64_t key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x + kMaxIndex) << 32) | static_cast<uint64_t>(y + kMaxIndex);
  }

  double cell_;
  std::unordered_map<uint64_t, std::vector<size_t>> items_;
};

}  // namespace forehand::geom
