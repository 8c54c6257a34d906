#pragma once
// How a Pursuit prey flees (envs.md 3.3, "Prey rule"; a3c3.md quirk 15, replicated): from the
// nearest predator (torus Manhattan, ties to the lowest index) it steps away along the axis
// on which it is *closer*, so it widens the smaller of the two separations.
#include <span>

#include "envs/api/rng.hpp"
#include "envs/poc/grid.hpp"

namespace ssl::envs::poc {

// The index of the nearest predator, ties to the lowest index.
int nearest_predator(Cell prey, std::span<const Cell> predators, int size);

// The prey's next cell (wrapped). Draws from `rng` only where the rule says "random": the sign
// when the offset on the chosen axis is 0, the axis when both offsets have equal size.
Cell prey_move(Cell prey, std::span<const Cell> predators, int size, Rng& rng);

}  // namespace ssl::envs::poc
