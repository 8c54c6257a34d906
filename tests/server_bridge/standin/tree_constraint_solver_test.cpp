#include "server_bridge/standin/physics/tree_constraint_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>

#include <random>

namespace ssl::standin {
namespace {

constexpr double kH = 0.02;

struct Problem {
  std::vector<SolverBody> bodies;
  std::vector<TreeJoint> joints;
  std::vector<ConstraintRow> rows;
};

// A random tree of `n` bodies (body i hangs from a random earlier one) with random rows.
Problem random_problem(std::mt19937& rng, int n, int extra_rows, double bound) {
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  Problem p;
  for (int i = 0; i < n; ++i) {
    SolverBody b;
    b.mass_kg = u(rng);
    Eigen::Matrix3d r = Eigen::Matrix3d::NullaryExpr([&] { return g(rng); });
    b.inertia = r * r.transpose() * 0.01 + Eigen::Matrix3d::Identity() * 0.001;
    b.velocity = Vector6d::NullaryExpr([&] { return g(rng); });
    b.force = Vector6d::NullaryExpr([&] { return 3 * g(rng); });
    p.bodies.push_back(b);
    if (i == 0) continue;
    TreeJoint j;
    j.child = i;
    j.parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    j.j_child = Eigen::Matrix<double, 5, 6>::NullaryExpr([&] { return g(rng); });
    j.j_parent = Eigen::Matrix<double, 5, 6>::NullaryExpr([&] { return g(rng); });
    j.c = Eigen::Matrix<double, 5, 1>::NullaryExpr([&] { return 0.1 * g(rng); });
    j.cfm.setConstant(1e-5);
    p.joints.push_back(j);
  }
  for (int e = 0; e < extra_rows; ++e) {
    ConstraintRow r;
    r.body1 = std::uniform_int_distribution<int>(0, n - 1)(rng);
    r.body2 = e % 3 == 0 ? -1 : std::uniform_int_distribution<int>(0, n - 1)(rng);
    if (r.body2 == r.body1) r.body2 = -1;
    r.j1 = Vector6d::NullaryExpr([&] { return g(rng); });
    if (r.body2 >= 0) r.j2 = Vector6d::NullaryExpr([&] { return g(rng); });
    r.c = g(rng);
    r.cfm = e % 2 ? 1e-5 : 1e-8;
    switch (e % 4) {
      case 0:
        r.lo = 0;
        break;  // a contact normal
      case 1:
        r.lo = -bound, r.hi = bound;
        break;  // a motor
      case 2:
        break;  // a friction row with mu infinite
      default:
        r.hi = 0;
        break;  // a stop from above
    }
    p.rows.push_back(r);
  }
  return p;
}

// The same problem as one dense boxed LCP, solved by projected Gauss-Seidel to convergence;
// returns the force J^T lambda per body.
std::vector<Vector6d> dense_reference(const Problem& p) {
  const int nb = static_cast<int>(p.bodies.size());
  std::vector<ConstraintRow> all;
  for (const auto& j : p.joints) {
    for (int k = 0; k < 5; ++k) {
      ConstraintRow r;
      r.body1 = j.child;
      r.body2 = j.parent;
      r.j1 = j.j_child.row(k).transpose();
      r.j2 = j.j_parent.row(k).transpose();
      r.c = j.c(k);
      r.cfm = j.cfm(k);
      all.push_back(r);
    }
  }
  all.insert(all.end(), p.rows.begin(), p.rows.end());
  const int m = static_cast<int>(all.size());
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, 6 * nb);
  Eigen::MatrixXd minv = Eigen::MatrixXd::Zero(6 * nb, 6 * nb);
  Eigen::VectorXd u(6 * nb);
  for (int b = 0; b < nb; ++b) {
    const auto& body = p.bodies[static_cast<std::size_t>(b)];
    minv.block<3, 3>(6 * b, 6 * b) = Eigen::Matrix3d::Identity() / body.mass_kg;
    minv.block<3, 3>(6 * b + 3, 6 * b + 3) = body.inertia.inverse();
    u.segment<6>(6 * b) = body.velocity / kH + minv.block<6, 6>(6 * b, 6 * b) * body.force;
  }
  Eigen::VectorXd c(m), lo(m), hi(m), cfm(m);
  for (int i = 0; i < m; ++i) {
    const auto& r = all[static_cast<std::size_t>(i)];
    jac.block<1, 6>(i, 6 * r.body1) = r.j1.transpose();
    if (r.body2 >= 0) jac.block<1, 6>(i, 6 * r.body2) += r.j2.transpose();
    c(i) = r.c;
    lo(i) = r.lo;
    hi(i) = r.hi;
    cfm(i) = r.cfm;
  }
  Eigen::MatrixXd a = jac * minv * jac.transpose();
  a.diagonal() += cfm / kH;
  const Eigen::VectorXd rhs = c / kH - jac * u;
  // Every side of every bounded row, tried in turn: the one feasible combination is the
  // solution (unique, A being positive definite).
  std::vector<int> bounded;
  for (int i = 0; i < m; ++i) {
    if (std::isfinite(lo(i)) || std::isfinite(hi(i))) bounded.push_back(i);
  }
  int combinations = 1;
  for (std::size_t i = 0; i < bounded.size(); ++i) combinations *= 3;
  Eigen::VectorXd x;
  bool found = false;
  for (int code = 0; code < combinations && !found; ++code) {
    std::vector<int> side(static_cast<std::size_t>(m), 0);
    int rest = code;
    bool possible = true;
    for (int i : bounded) {
      side[static_cast<std::size_t>(i)] = rest % 3;
      rest /= 3;
      if ((side[static_cast<std::size_t>(i)] == 1 && !std::isfinite(lo(i))) ||
          (side[static_cast<std::size_t>(i)] == 2 && !std::isfinite(hi(i)))) {
        possible = false;
      }
    }
    if (!possible) continue;
    // Rows at a bound have x fixed; the others solve their equations.
    Eigen::MatrixXd sys = a;
    Eigen::VectorXd b = rhs;
    for (int i = 0; i < m; ++i) {
      if (side[static_cast<std::size_t>(i)] == 0) continue;
      sys.row(i).setZero();
      sys(i, i) = 1;
      b(i) = side[static_cast<std::size_t>(i)] == 1 ? lo(i) : hi(i);
    }
    const Eigen::VectorXd candidate = sys.partialPivLu().solve(b);
    const Eigen::VectorXd w = a * candidate - rhs;
    bool ok = true;
    for (int i : bounded) {
      const double tol = 1e-9 * (1 + rhs.cwiseAbs().maxCoeff());
      switch (side[static_cast<std::size_t>(i)]) {
        case 0:
          ok = ok && candidate(i) >= lo(i) - 1e-9 && candidate(i) <= hi(i) + 1e-9;
          break;
        case 1:
          ok = ok && w(i) >= -tol;
          break;
        default:
          ok = ok && w(i) <= tol;
          break;
      }
    }
    if (ok) {
      x = candidate;
      found = true;
    }
  }
  EXPECT_TRUE(found);
  if (!found) return std::vector<Vector6d>(static_cast<std::size_t>(nb), Vector6d::Zero());
  const Eigen::VectorXd f = jac.transpose() * x;
  std::vector<Vector6d> out(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) out[static_cast<std::size_t>(b)] = f.segment<6>(6 * b);
  return out;
}

TEST(TreeConstraintSolver, MatchesTheDenseBoxedProblemOnRandomTrees) {
  std::mt19937 rng(7);
  int pivoted = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Problem p = random_problem(rng, 2 + trial % 6, trial % 9, trial % 2 ? 0.5 : 50.0);
    TreeConstraintSolver solver;
    ASSERT_TRUE(solver.solve(p.bodies, p.joints, p.rows, kH)) << "trial " << trial;
    pivoted += solver.pivots_last_solve() > 0;
    const auto want = dense_reference(p);
    for (std::size_t b = 0; b < p.bodies.size(); ++b) {
      const double scale = 1 + want[b].norm();
      EXPECT_LT((solver.constraint_force()[b] - want[b]).norm() / scale, 1e-6)
          << "trial " << trial << " body " << b;
    }
  }
  EXPECT_GT(pivoted, 5);  // the bounds were active in many of the trials
}

TEST(TreeConstraintSolver, AForestOfTwoTreesSolvesEachOnItsOwn) {
  std::mt19937 rng(3);
  Problem a = random_problem(rng, 4, 3, 5), b = random_problem(rng, 3, 2, 5);
  Problem both = a;
  const int shift = static_cast<int>(a.bodies.size());
  both.bodies.insert(both.bodies.end(), b.bodies.begin(), b.bodies.end());
  for (auto j : b.joints) {
    j.child += shift;
    j.parent += shift;
    both.joints.push_back(j);
  }
  for (auto r : b.rows) {
    r.body1 += shift;
    if (r.body2 >= 0) r.body2 += shift;
    both.rows.push_back(r);
  }
  TreeConstraintSolver s_a, s_b, s_both;
  ASSERT_TRUE(s_a.solve(a.bodies, a.joints, a.rows, kH));
  ASSERT_TRUE(s_b.solve(b.bodies, b.joints, b.rows, kH));
  ASSERT_TRUE(s_both.solve(both.bodies, both.joints, both.rows, kH));
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_LT((s_both.constraint_force()[i] - s_a.constraint_force()[i]).norm(), 1e-8);
  }
  for (std::size_t i = 0; i < b.bodies.size(); ++i) {
    EXPECT_LT((s_both.constraint_force()[i + a.bodies.size()] - s_b.constraint_force()[i]).norm(), 1e-8);
  }
}

}  // namespace
}  // namespace ssl::standin
