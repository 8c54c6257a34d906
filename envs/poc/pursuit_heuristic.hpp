#pragma once
// The centralized controller for Pursuit: explore, then corner. It sees what the predators
// see (their windows and positions, envs.md 3.3), remembers for a few steps where prey were,
// and:
// - with no prey known, sends each predator towards the cells seen longest ago, the others'
//   coming windows excluded, so the team sweeps the torus;
// - with prey known, searches every joint move (5^N) one step ahead, using the prey's own
//   flight rule (pursuit_prey.hpp) to score where each prey will be: a capture now, a prey
//   that will flee into a predator, or one left next to a predator (caught next step) score
//   highest; predator collisions are avoided; otherwise the team closes in.
#include <vector>

#include "envs/api/joint_policy.hpp"
#include "envs/poc/grid.hpp"
#include "envs/poc/pursuit.hpp"

namespace ssl::envs::poc {

class PursuitHeuristic final : public JointPolicy {
 public:
  explicit PursuitHeuristic(const PursuitConfig& config);

  void reset(std::uint64_t seed) override;
  void act(const TimeStep& step, std::span<int> actions) override;
  std::unique_ptr<JointPolicy> clone() const override;

 private:
  struct Sighting {
    Cell cell;
    int age = 0;     // steps since it was seen there
    Cell velocity;   // its last step, when known
  };
  Cell velocity_from(Cell c) const;

  void read_observations(const TimeStep& step);
  void explore(std::span<int> actions);
  void corner(std::span<int> actions);
  double score_joint_move(const std::vector<Cell>& next) const;
  std::size_t index(Cell c) const { return static_cast<std::size_t>(c.y * size_ + c.x); }

  int size_;
  int window_;
  int num_predators_;
  int time_ = 0;
  std::vector<int> last_seen_;  // per cell, the time it was last inside a window
  std::vector<Sighting> prey_;   // prey seen now or lately
  std::vector<Cell> predators_;
  std::vector<int> heading_;  // each predator's last exploring action, to keep sweeping straight
  // Scratch, kept to avoid allocating per step.
  std::vector<Cell> next_;
  std::vector<bool> claimed_;
  std::vector<Sighting> seen_now_;
  std::vector<Cell> sides_;                           // cells around the target prey
  std::vector<Cell> goals_;                           // where each predator heads this step
  std::vector<std::vector<std::size_t>> side_orders_;  // predator i takes sides_[order[i]]
};

}  // namespace ssl::envs::poc
