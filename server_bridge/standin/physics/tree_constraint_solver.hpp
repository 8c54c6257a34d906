#pragma once
// Constraint forces of jointed bodies as ODE's dWorldStep defines them (the same rows, the same
// equations: A lambda = rhs with A = J M^-1 J^T + cfm/h and a boxed complementarity on the
// bounded rows), solved in time linear in the number of hinges instead of cubic in the number
// of rows.
//
// Why: a NAO is 23 bodies and 22 hinges, 110 equality rows before its motors and contacts, and
// ODE factors them as one dense matrix every step (about 87% of a moving robot's cycle). The
// hinges of a robot form a tree, and over a tree the equality rows factor without fill-in
// (Baraff, "Linear-time dynamics using Lagrange multipliers", SIGGRAPH 1996): bodies and hinges
// are the nodes of one block-sparse system, eliminated leaves first. The few bounded rows
// (motors, stops, contacts) are then a small dense boxed LCP on their Schur complement, solved
// by block principal pivoting. The result is the unique solution ODE's solver also finds, to
// rounding (A is positive definite: every row has a positive cfm).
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

// A hinge's five equality rows between `child` (ODE's body 1) and `parent` (body 2). Every body
// is the child of at most one tree joint, and the tree joints form a forest.
struct TreeJoint {
  int child = -1;
  int parent = -1;
  Eigen::Matrix<double, 5, 6> j_child = Eigen::Matrix<double, 5, 6>::Zero();
  Eigen::Matrix<double, 5, 6> j_parent = Eigen::Matrix<double, 5, 6>::Zero();
  Eigen::Matrix<double, 5, 1> c = Eigen::Matrix<double, 5, 1>::Zero();    // ODE's c (velocity)
  Eigen::Matrix<double, 5, 1> cfm = Eigen::Matrix<double, 5, 1>::Zero();  // ODE's cfm (unscaled)
};

// Any other row (a motor, a stop, a contact's normal or friction row) on one or two bodies.
struct ConstraintRow {
  int body1 = -1;
  int body2 = -1;  // -1: the static world
  Vector6d j1 = Vector6d::Zero();
  Vector6d j2 = Vector6d::Zero();
  double c = 0;
  double cfm = 0;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
};

class TreeConstraintSolver {
 public:
  // Solves one step of length h. On success `constraint_force()` holds, per body, the force and
  // torque J^T lambda that the joints and rows apply (to be added to the body's accumulators
  // before a free-body step), and `row_lambda()` each row's lambda. Fails (false) only when the
  // pivoting does not settle, which leaves the step to ODE.
  bool solve(const std::vector<SolverBody>& bodies, const std::vector<TreeJoint>& joints,
             const std::vector<ConstraintRow>& rows, double h);

  const std::vector<Vector6d>& constraint_force() const { return force_; }
  const std::vector<double>& row_lambda() const { return lambda_; }
  int pivots_last_solve() const { return pivots_; }

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix5d = Eigen::Matrix<double, 5, 5>;
  using Vector5d = Eigen::Matrix<double, 5, 1>;

  void factor(const std::vector<SolverBody>& bodies, const std::vector<TreeJoint>& joints, double h);
  // Solves K [a; y] = [body_rhs; joint_rhs]; leaves the body part in a_.
  void tree_solve(const std::vector<TreeJoint>& joints);
  bool solve_box(int n, const std::vector<ConstraintRow>& rows);

  // Elimination order: every node before its parent. Nodes 0..nb-1 are bodies, nb.. joints.
  std::vector<int> order_;
  std::vector<std::vector<int>> body_children_;  // tree joints whose parent is the body
  std::vector<int> body_parent_joint_;
  std::vector<Matrix6d> body_dinv_;
  std::vector<Matrix5d> joint_dinv_;
  std::vector<Vector6d> body_rhs_, body_z_, a_;
  std::vector<Vector5d> joint_rhs_, joint_z_, joint_x_;
  std::vector<Vector6d> u_, a0_, force_;
  std::vector<std::vector<Vector6d>> response_;  // per row: body accelerations per unit lambda
  Eigen::MatrixXd s_;
  Eigen::VectorXd b_, x_, w_;
  std::vector<double> lambda_;
  std::vector<int> state_;  // per row: 0 free, 1 at lo, 2 at hi
  int pivots_ = 0;
  int nb_ = 0;
};

}  // namespace ssl::standin
