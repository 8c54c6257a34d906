#include "envs/poc/pursuit_heuristic.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <limits>

namespace ssl::envs::poc {
namespace {

// A sighting is trusted for this many steps after the prey left every window; prey move one
// cell a step, so an old sighting soon points the team the wrong way.
constexpr int kMemorySteps = 3;
// Staleness saturates: a cell unseen for this long is as interesting as one never seen.
constexpr int kStaleCap = 40;
// How far ahead the sweep looks along each direction.
constexpr int kLookAhead = 3;

// Score weights of the one-step search (see pursuit_heuristic.hpp).
constexpr double kCaptureNow = 10.0;
constexpr double kFleesIntoPredator = 10.0;
constexpr double kAdjacentAfterFlight = 6.0;
constexpr double kStacked = -8.0;
constexpr double kDistance = -0.3;
// The cells around the target prey the predators close in on: the four sides at this
// distance (and, with more than four predators, one further out).
constexpr int kSideRadius = 2;
// How far along a running prey's track an interception is looked for.
constexpr int kInterceptHorizon = 12;
constexpr std::array<Cell, 4> kSideOffsets = {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}};

// The possible flights of a prey from its nearest predator, with their probabilities: the
// same rule as pursuit_prey.cpp, with each coin flip enumerated instead of drawn.
int prey_outcomes(Cell prey, const std::vector<Cell>& predators, int size, Cell out[4], double p[4]) {
  int best = std::numeric_limits<int>::max();
  Cell near;
  for (const Cell& q : predators) {
    const int d = torus_manhattan(prey, q, size);
    if (d < best) {
      best = d;
      near = q;
    }
  }
  const int dx = torus_delta(near.x, prey.x, size);
  const int dy = torus_delta(near.y, prey.y, size);
  int count = 0;
  const auto add_along = [&](bool along_y, double weight) {
    const int d = along_y ? dy : dx;
    const int signs[2] = {d != 0 ? (d > 0 ? 1 : -1) : 1, -1};
    const int num_signs = d != 0 ? 1 : 2;
    for (int s = 0; s < num_signs; ++s) {
      out[count] = along_y ? Cell{prey.x, wrap(prey.y + signs[s], size)}
                           : Cell{wrap(prey.x + signs[s], size), prey.y};
      p[count] = weight / num_signs;
      ++count;
    }
  };
  if (std::abs(dx) > std::abs(dy)) {
    add_along(true, 1.0);
  } else if (std::abs(dx) < std::abs(dy)) {
    add_along(false, 1.0);
  } else {
    add_along(true, 0.5);
    add_along(false, 0.5);
  }
  return count;
}

}  // namespace

PursuitHeuristic::PursuitHeuristic(const PursuitConfig& config)
    : size_(config.grid_size),
      window_(config.window),
      num_predators_(config.num_predators),
      last_seen_(static_cast<std::size_t>(config.grid_size * config.grid_size), -kStaleCap),
      predators_(static_cast<std::size_t>(config.num_predators)),
      heading_(static_cast<std::size_t>(config.num_predators), kStay),
      next_(static_cast<std::size_t>(config.num_predators)),
      claimed_(last_seen_.size(), false) {
  prey_.reserve(static_cast<std::size_t>(config.num_prey) * 2);
  // Every way of giving the predators distinct sides (the assignment is searched by brute
  // force; there are at most 6 predators).
  sides_.resize(static_cast<std::size_t>(config.num_predators));
  goals_.resize(sides_.size());
  std::vector<std::size_t> perm(sides_.size());
  std::iota(perm.begin(), perm.end(), std::size_t{0});
  do {
    side_orders_.push_back(perm);
  } while (std::next_permutation(perm.begin(), perm.end()));
  seen_now_.reserve(static_cast<std::size_t>(config.num_prey) * 2);
}

void PursuitHeuristic::reset(std::uint64_t /*seed*/) {
  time_ = 0;
  std::fill(last_seen_.begin(), last_seen_.end(), -kStaleCap);
  std::fill(heading_.begin(), heading_.end(), kStay);
  prey_.clear();
}

std::unique_ptr<JointPolicy> PursuitHeuristic::clone() const {
  return std::make_unique<PursuitHeuristic>(*this);
}

void PursuitHeuristic::act(const TimeStep& step, std::span<int> actions) {
  read_observations(step);
  if (prey_.empty()) {
    explore(actions);
  } else {
    corner(actions);
  }
  ++time_;
}

// The last step of a prey now at `c`: from a sighting of the step before one cell away (prey
// move one cell a step), else none known.
Cell PursuitHeuristic::velocity_from(Cell c) const {
  for (const Sighting& old : prey_) {
    if (old.age == 0 && torus_manhattan(old.cell, c, size_) == 1) {
      return Cell{torus_delta(old.cell.x, c.x, size_), torus_delta(old.cell.y, c.y, size_)};
    }
  }
  return Cell{0, 0};
}

void PursuitHeuristic::read_observations(const TimeStep& step) {
  const int h = window_ / 2;
  const int position = window_ * window_ * 2;
  for (int i = 0; i < num_predators_; ++i) {
    predators_[static_cast<std::size_t>(i)] =
        Cell{static_cast<int>(step.observations(i, position)) + size_ / 2,
             static_cast<int>(step.observations(i, position + 1)) + size_ / 2};
  }
  seen_now_.clear();
  for (int i = 0; i < num_predators_; ++i) {
    const Cell p = predators_[static_cast<std::size_t>(i)];
    int k = 0;
    for (int ox = -h; ox <= h; ++ox) {
      for (int oy = -h; oy <= h; ++oy, k += 2) {
        const Cell c{wrap(p.x + ox, size_), wrap(p.y + oy, size_)};
        last_seen_[index(c)] = time_;
        if (step.observations(i, k + 1) > 0.5F &&
            std::none_of(seen_now_.begin(), seen_now_.end(), [&](const Sighting& s) { return s.cell == c; })) {
          seen_now_.push_back(Sighting{c, 0, velocity_from(c)});
        }
      }
    }
  }
  // Old sightings survive only while their cell is out of view (in view and empty means the
  // prey moved or was caught) and for a few steps.
  // Dead reckoning: a prey out of view is assumed to keep its last step.
  for (const Sighting& old : prey_) {
    const Cell ahead{wrap(old.cell.x + old.velocity.x, size_), wrap(old.cell.y + old.velocity.y, size_)};
    if (old.age + 1 < kMemorySteps && last_seen_[index(ahead)] != time_) {
      seen_now_.push_back(Sighting{ahead, old.age + 1, old.velocity});
    }
  }
  prey_.swap(seen_now_);
}

void PursuitHeuristic::explore(std::span<int> actions) {
  const int h = window_ / 2;
  std::fill(claimed_.begin(), claimed_.end(), false);
  for (int i = 0; i < num_predators_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Cell p = predators_[k];
    int best_action = kStay;
    double best_score = -1.0;
    for (int a = 0; a < kNumGridActions - 1; ++a) {
      double score = a == heading_[k] ? 0.5 : 0.0;  // keep sweeping straight on ties
      Cell centre = p;
      for (int step = 1; step <= kLookAhead; ++step) {
        centre = moved(centre, a, size_);
        const double weight = 1.0 / step;
        for (int ox = -h; ox <= h; ++ox) {
          for (int oy = -h; oy <= h; ++oy) {
            const Cell c{wrap(centre.x + ox, size_), wrap(centre.y + oy, size_)};
            if (claimed_[index(c)]) continue;
            score += weight * std::min(kStaleCap, time_ - last_seen_[index(c)]);
          }
        }
      }
      if (score > best_score) {
        best_score = score;
        best_action = a;
      }
    }
    actions[k] = best_action;
    heading_[k] = best_action;
    // The cells this predator will sweep are not worth another predator's trip.
    Cell centre = p;
    for (int step = 1; step <= kLookAhead; ++step) {
      centre = moved(centre, best_action, size_);
      for (int ox = -h; ox <= h; ++ox) {
        for (int oy = -h; oy <= h; ++oy) {
          claimed_[index(Cell{wrap(centre.x + ox, size_), wrap(centre.y + oy, size_)})] = true;
        }
      }
    }
  }
}

double PursuitHeuristic::score_joint_move(const std::vector<Cell>& next) const {
  double score = 0.0;
  for (std::size_t i = 0; i < next.size(); ++i) {
    for (std::size_t j = i + 1; j < next.size(); ++j) {
      if (next[i] == next[j]) score += kStacked;
    }
  }
  Cell outcomes[4];
  double prob[4];
  for (const Sighting& s : prey_) {
    if (std::find(next.begin(), next.end(), s.cell) != next.end()) {
      score += kCaptureNow;
      continue;
    }
    // Older sightings count for less: the prey has likely moved on.
    const double trust = 1.0 / (1 + s.age);
    const int count = prey_outcomes(s.cell, next, size_, outcomes, prob);
    for (int o = 0; o < count; ++o) {
      int nearest = std::numeric_limits<int>::max();
      for (const Cell& q : next) nearest = std::min(nearest, torus_manhattan(outcomes[o], q, size_));
      if (nearest == 0) {
        score += trust * prob[o] * kFleesIntoPredator;
      } else if (nearest == 1) {
        score += trust * prob[o] * kAdjacentAfterFlight;
      }
    }
  }
  for (std::size_t i = 0; i < next.size(); ++i) {
    score += kDistance * torus_manhattan(next[i], goals_[i], size_);
  }
  return score;
}

void PursuitHeuristic::corner(std::span<int> actions) {
  const auto n = static_cast<std::size_t>(num_predators_);
  // The target is the known prey the team as a whole is closest to.
  int best_sum = std::numeric_limits<int>::max();
  Cell target = prey_.front().cell;
  Cell velocity = prey_.front().velocity;
  for (const Sighting& s : prey_) {
    int sum = 0;
    for (const Cell& p : predators_) sum += torus_manhattan(p, s.cell, size_);
    sum += static_cast<int>(n) * s.age;
    if (sum < best_sum) {
      best_sum = sum;
      target = s.cell;
      velocity = s.velocity;
    }
  }
  for (std::size_t k = 0; k < sides_.size(); ++k) {
    const Cell d = kSideOffsets[k % kSideOffsets.size()];
    const int r = kSideRadius + static_cast<int>(k / kSideOffsets.size());
    sides_[k] = Cell{wrap(target.x + r * d.x, size_), wrap(target.y + r * d.y, size_)};
  }
  // Close in from every side: the predators take the cells around the target (the
  // assignment with the least total walk), so that whichever way it flees it meets one...
  int best_total = std::numeric_limits<int>::max();
  for (const auto& perm : side_orders_) {
    int total = 0;
    for (std::size_t i = 0; i < n; ++i) total += torus_manhattan(predators_[i], sides_[perm[i]], size_);
    if (total < best_total) {
      best_total = total;
      for (std::size_t i = 0; i < n; ++i) goals_[i] = sides_[perm[i]];
    }
  }
  // ...except that a predator that can get ahead of a running prey (reach a cell of its
  // straight-line track no later than it does) heads there: chasing from behind never gains.
  if (velocity.x != 0 || velocity.y != 0) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 1; k <= kInterceptHorizon; ++k) {
        const Cell on_track{wrap(target.x + k * velocity.x, size_), wrap(target.y + k * velocity.y, size_)};
        if (torus_manhattan(predators_[i], on_track, size_) <= k) {
          goals_[i] = on_track;
          break;
        }
      }
    }
  }
  std::vector<int>::size_type total = 1;
  for (std::size_t i = 0; i < n; ++i) total *= kNumGridActions;
  double best = -std::numeric_limits<double>::infinity();
  std::size_t best_code = 0;
  for (std::size_t code = 0; code < total; ++code) {
    std::size_t rest = code;
    for (std::size_t i = 0; i < n; ++i) {
      next_[i] = moved(predators_[i], static_cast<int>(rest % kNumGridActions), size_);
      rest /= kNumGridActions;
    }
    const double s = score_joint_move(next_);
    if (s > best) {
      best = s;
      best_code = code;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    actions[i] = static_cast<int>(best_code % kNumGridActions);
    best_code /= kNumGridActions;
    heading_[i] = kStay;
  }
}

}  // namespace ssl::envs::poc
