#include "envs/poc/pursuit_prey.hpp"

#include <cstdlib>
#include <limits>

namespace ssl::envs::poc {

int nearest_predator(Cell prey, std::span<const Cell> predators, int size) {
  int best = -1;
  int best_d = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < predators.size(); ++i) {
    const int d = torus_manhattan(prey, predators[i], size);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Cell prey_move(Cell prey, std::span<const Cell> predators, int size, Rng& rng) {
  const int k = nearest_predator(prey, predators, size);
  if (k < 0) return prey;
  const Cell p = predators[static_cast<std::size_t>(k)];
  const int dx = torus_delta(p.x, prey.x, size);  // prey - predator, torus-centred
  const int dy = torus_delta(p.y, prey.y, size);
  const auto away = [&rng](int d) { return d != 0 ? (d > 0 ? 1 : -1) : (rng.coin() ? 1 : -1); };
  bool along_y;
  if (std::abs(dx) > std::abs(dy)) {
    along_y = true;
  } else if (std::abs(dx) < std::abs(dy)) {
    along_y = false;
  } else {
    along_y = rng.coin();
  }
  if (along_y) return Cell{prey.x, wrap(prey.y + away(dy), size)};
  return Cell{wrap(prey.x + away(dx), size), prey.y};
}

}  // namespace ssl::envs::poc
