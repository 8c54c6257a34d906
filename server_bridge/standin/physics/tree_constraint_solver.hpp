#pragma once
// Constraint forces of jointed bodies as ODE's dWorldStep defines them (the same rows, the same
// equations: A lambda = rhs with A = J M^-1 J^T + cfm/h and a boxed complementarity on the
// bounded rows), solved in time linear in the number of bodies instead of cubic in the number
// of rows.
//
// Why: a NAO is 23 bodies and 22 hinges, 132 rows before its contacts, and ODE factors them as
// one dense matrix every step (about 87% of a moving robot's cycle). The hinges of a robot form
// a tree, and over a tree the rows factor without fill-in (Baraff, "Linear-time dynamics using
// Lagrange multipliers", SIGGRAPH 1996): bodies and groups of rows are the nodes of one
// block-sparse system, eliminated leaves first. The bounded rows (motors, stops, contact
// normals) are found by block principal pivoting (Judice and Pires 1994, with Murty's
// single-row rule as the fallback that always ends): a row at a bound becomes a known force,
// the others are solved for, and the guess is corrected until every row is feasible. Each guess
// costs one factorization of the tree, so a robot whose motors do not saturate costs one.
// The result is the unique solution ODE's solver also finds, to rounding (A is positive
// definite: every row has a positive cfm).
#include <Eigen/Core>

#include <limits>
#include <vector>

namespace ssl::standin {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct SolverBody {
  double mass_kg = 1;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // world frame, about the centre of mass
  Vector6d velocity = Vector6d::Zero();                   // linear, angular (world)
  Vector6d force = Vector6d::Zero();                      // external force and torque this step
};

// One row on the bodies of its group: J = [j1 for body 1, j2 for body 2].
struct ConstraintRow {
  Vector6d j1 = Vector6d::Zero();
  Vector6d j2 = Vector6d::Zero();
  double c = 0;    // ODE's c: the wanted constraint velocity
  double cfm = 0;  // ODE's cfm, before it is divided by h
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

// Up to six rows between body 1 and its parent body 2 in the tree (a hinge with its motor or
// stop), or on body 1 alone against the static world (body2 -1: a contact). Every body is body
// 1 of at most one group with a body 2, and those groups form a forest.
struct ConstraintGroup {
  int body1 = -1;
  int body2 = -1;
  int first_row = 0;
  int rows = 0;
};

class TreeConstraintSolver {
 public:
  static constexpr int kMaxGroupRows = 6;

  // Solves one step of length h. On success `constraint_force()` holds, per body, the force and
  // torque J^T lambda of all rows (to be added to the body's accumulators before a free-body
  // step), and `row_lambda()` each row's lambda. Fails (false) when the groups do not form a
  // forest or the pivoting does not settle, which leaves the step to ODE.
  bool solve(const std::vector<SolverBody>& bodies, const std::vector<ConstraintGroup>& groups,
             const std::vector<ConstraintRow>& rows, double h);

  const std::vector<Vector6d>& constraint_force() const { return force_; }
  const std::vector<double>& row_lambda() const { return lambda_; }
  // Guesses the last solve made (1 when no bound was reached).
  int factorizations_last_solve() const { return factorizations_; }

 private:
  // A group's free rows fill the first rows of fixed 6-row blocks, the rest zero (and a unit
  // diagonal, so that they solve to nothing): fixed sizes keep Eigen's arithmetic independent
  // of where the data sits in memory, which runtime-sized blocks are not (vectorized loops peel
  // to an alignment), and the stand-in must step bit-identically run after run.
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using GroupJacobian = Matrix6d;
  using GroupSquare = Matrix6d;
  using GroupVector = Vector6d;

  // False when the groups do not form a forest over the bodies.
  bool build_order(const std::vector<SolverBody>& bodies, const std::vector<ConstraintGroup>& groups);
  // Factors and solves the system of the rows now free, the others held at their bounds.
  void solve_free_rows(const std::vector<SolverBody>& bodies, const std::vector<ConstraintGroup>& groups,
                       const std::vector<ConstraintRow>& rows, double h);

  // Nodes 0..nb-1 are bodies, nb.. groups; every node comes before its parent.
  std::vector<int> order_;
  std::vector<std::vector<int>> body_children_;  // groups hanging from the body (tree and leaf)
  std::vector<int> body_parent_group_;
  int nb_ = 0;
  // Per group: its free rows this guess, their Jacobian blocks and the factors.
  std::vector<std::vector<int>> free_;
  std::vector<GroupJacobian> j1_, j2_;
  std::vector<GroupSquare> group_dinv_;
  std::vector<GroupJacobian> dinv_j2_;  // D^-1 J2: the group's back-substitution from body 2
  std::vector<GroupVector> group_rhs_, group_z_, group_x_;
  std::vector<Matrix6d> body_dinv_;
  std::vector<Matrix6d> body_dinv_j1t_;
  std::vector<Vector6d> body_z_, a_, u_, held_force_, force_;
  std::vector<Eigen::Matrix3d> inverse_inertia_;
  std::vector<double> lambda_;
  std::vector<int> state_;  // per row: 0 free, 1 at lo, 2 at hi
  std::vector<char> bad_;
  int factorizations_ = 0;
};

}  // namespace ssl::standin
