#pragma once
// The grid worlds' shared geometry (envs.md 3): five actions, 0 = (0,+1), 1 = (0,-1),
// 2 = (+1,0), 3 = (-1,0), 4 = stay, and torus wrapping for Hidden Reward, Navigation and
// Pursuit.
#include <array>
#include <cstdlib>

namespace ssl::envs::poc {

struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

inline constexpr int kNumGridActions = 5;
inline constexpr int kStay = 4;
inline constexpr std::array<Cell, kNumGridActions> kGridMoves = {
    Cell{0, 1}, Cell{0, -1}, Cell{1, 0}, Cell{-1, 0}, Cell{0, 0}};

inline int wrap(int v, int size) {
  const int m = v % size;
  return m < 0 ? m + size : m;
}

inline Cell moved(Cell c, int action, int size) {
  const Cell d = kGridMoves[static_cast<std::size_t>(action)];
  return Cell{wrap(c.x + d.x, size), wrap(c.y + d.y, size)};
}

// The shortest signed offset from `from` to `to` on a ring of `size` cells, in
// [-size/2, size/2] (for an even size both ends can occur; +size/2 is chosen).
inline int torus_delta(int from, int to, int size) {
  int d = wrap(to - from, size);
  if (d > size / 2) d -= size;
  return d;
}

inline int torus_manhattan(Cell a, Cell b, int size) {
  return std::abs(torus_delta(a.x, b.x, size)) + std::abs(torus_delta(a.y, b.y, size));
}

inline int manhattan(Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

// The action for one step along an axis: +y, -y, +x, -x.
inline int action_along_y(int sign) { return sign > 0 ? 0 : 1; }
inline int action_along_x(int sign) { return sign > 0 ? 2 : 3; }

// One step along a shortest torus path from `from` to `to` (x first), or stay when there.
inline int step_toward(Cell from, Cell to, int size) {
  const int dx = torus_delta(from.x, to.x, size);
  const int dy = torus_delta(from.y, to.y, size);
  if (dx != 0) return action_along_x(dx);
  if (dy != 0) return action_along_y(dy);
  return kStay;
}

}  // namespace ssl::envs::poc
