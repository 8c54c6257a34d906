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
  std::vector<ConstraintGroup> groups;
  std::vector<ConstraintRow> rows;
};

// cfm as a robot's rows have it: 1e-8 on a hinge's motor or stop, the world's 1e-5 elsewhere.
ConstraintRow random_row(std::mt19937& rng, bool two_bodies, int kind, double bound) {
  std::normal_distribution<double> g(0, 1);
  ConstraintRow r;
  r.j1 = Vector6d::NullaryExpr([&] { return g(rng); });
  if (two_bodies) r.j2 = Vector6d::NullaryExpr([&] { return g(rng); });
  r.c = g(rng);
  r.cfm = two_bodies && kind != 3 ? 1e-8 : 1e-5;
  switch (kind) {
    case 0:
      r.lo = 0;
      break;  // a contact normal
    case 1:
      r.lo = -bound, r.hi = bound;
      break;  // a motor
    case 2:
      r.hi = 0;
      break;  // a stop from above
    default:
      break;  // an equality row
  }
  return r;
}

// A random tree of `n` bodies (body i hangs from a random earlier one by five equality rows and
// sometimes a bounded sixth) with `leaves` groups of one to three rows on single bodies.
Problem random_problem(std::mt19937& rng, int n, int leaves, double bound) {
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  Problem p;
  int kind = 0;
  for (int i = 0; i < n; ++i) {
    SolverBody b;
    b.mass_kg = u(rng);
    Eigen::Matrix3d r = Eigen::Matrix3d::NullaryExpr([&] { return g(rng); });
    b.inertia = r * r.transpose() * 0.01 + Eigen::Matrix3d::Identity() * 0.001;
    b.velocity = Vector6d::NullaryExpr([&] { return g(rng); });
    b.force = Vector6d::NullaryExpr([&] { return 3 * g(rng); });
    p.bodies.push_back(b);
    if (i == 0) continue;
    ConstraintGroup group{i, std::uniform_int_distribution<int>(0, i - 1)(rng),
                          static_cast<int>(p.rows.size()), 5};
    for (int k = 0; k < 5; ++k) p.rows.push_back(random_row(rng, true, 3, bound));
    if (i % 2) {
      p.rows.push_back(random_row(rng, true, kind++ % 3, bound));
      group.rows = 6;
    }
    p.groups.push_back(group);
  }
  for (int e = 0; e < leaves; ++e) {
    const int rows = 1 + e % 3;
    p.groups.push_back(
        {std::uniform_int_distribution<int>(0, n - 1)(rng), -1, static_cast<int>(p.rows.size()), rows});
    p.rows.push_back(random_row(rng, false, kind++ % 3, bound));
    for (int k = 1; k < rows; ++k) p.rows.push_back(random_row(rng, false, 3, bound));
  }
  return p;
}

// The same problem as one dense boxed LCP; returns the force J^T lambda per body.
std::vector<Vector6d> dense_reference(const Problem& p) {
  const int nb = static_cast<int>(p.bodies.size());
  const int m = static_cast<int>(p.rows.size());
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
  for (const auto& gr : p.groups) {
    for (int i = gr.first_row; i < gr.first_row + gr.rows; ++i) {
      const auto& r = p.rows[static_cast<std::size_t>(i)];
      jac.block<1, 6>(i, 6 * gr.body1) = r.j1.transpose();
      if (gr.body2 >= 0) jac.block<1, 6>(i, 6 * gr.body2) += r.j2.transpose();
      c(i) = r.c;
      lo(i) = r.lo;
      hi(i) = r.hi;
      cfm(i) = r.cfm;
    }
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
  int pivoted = 0, solved = 0;
  const int trials = 60;
  for (int trial = 0; trial < trials; ++trial) {
    const Problem p = random_problem(rng, 2 + trial % 7, trial % 5, trial % 2 ? 0.5 : 50.0);
    TreeConstraintSolver solver;
    // Random rows over-constrain bodies far beyond a robot's, cfm alone keeping them apart;
    // the pivoting may then not settle, and says so (the step goes to ODE).
    if (!solver.solve(p.bodies, p.groups, p.rows, kH)) continue;
    ++solved;
    pivoted += solver.factorizations_last_solve() > 1;
    const auto want = dense_reference(p);
    for (std::size_t b = 0; b < p.bodies.size(); ++b) {
      const double scale = 1 + want[b].norm();
      EXPECT_LT((solver.constraint_force()[b] - want[b]).norm() / scale, 1e-6)
          << "trial " << trial << " body " << b;
    }
  }
  EXPECT_GE(solved, trials * 9 / 10);
  EXPECT_GT(pivoted, 10);  // the bounds were active in many of the trials
}

TEST(TreeConstraintSolver, AForestOfTwoTreesSolvesEachOnItsOwn) {
  std::mt19937 rng(3);
  Problem a = random_problem(rng, 4, 3, 5), b = random_problem(rng, 3, 2, 5);
  Problem both = a;
  const int shift = static_cast<int>(a.bodies.size());
  const int row_shift = static_cast<int>(a.rows.size());
  both.bodies.insert(both.bodies.end(), b.bodies.begin(), b.bodies.end());
  both.rows.insert(both.rows.end(), b.rows.begin(), b.rows.end());
  for (auto g : b.groups) {
    g.body1 += shift;
    if (g.body2 >= 0) g.body2 += shift;
    g.first_row += row_shift;
    both.groups.push_back(g);
  }
  TreeConstraintSolver s_a, s_b, s_both;
  ASSERT_TRUE(s_a.solve(a.bodies, a.groups, a.rows, kH));
  ASSERT_TRUE(s_b.solve(b.bodies, b.groups, b.rows, kH));
  ASSERT_TRUE(s_both.solve(both.bodies, both.groups, both.rows, kH));
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_LT((s_both.constraint_force()[i] - s_a.constraint_force()[i]).norm(), 1e-8);
  }
  for (std::size_t i = 0; i < b.bodies.size(); ++i) {
    EXPECT_LT((s_both.constraint_force()[i + a.bodies.size()] - s_b.constraint_force()[i]).norm(), 1e-8);
  }
}

TEST(TreeConstraintSolver, GroupsThatAreNotAForestAreRefused) {
  std::mt19937 rng(5);
  Problem loop = random_problem(rng, 3, 0, 5);
  // A third hinge closing the chain into a loop: body 0 then has a parent too.
  loop.groups.push_back({0, 2, static_cast<int>(loop.rows.size()), 5});
  for (int k = 0; k < 5; ++k) loop.rows.push_back(random_row(rng, true, 3, 5));
  TreeConstraintSolver solver;
  EXPECT_FALSE(solver.solve(loop.bodies, loop.groups, loop.rows, kH));
  Problem two_parents = random_problem(rng, 3, 0, 5);
  two_parents.groups.push_back({2, 0, static_cast<int>(two_parents.rows.size()), 5});
  for (int k = 0; k < 5; ++k) two_parents.rows.push_back(random_row(rng, true, 3, 5));
  EXPECT_FALSE(solver.solve(two_parents.bodies, two_parents.groups, two_parents.rows, kH));
  Problem too_many = random_problem(rng, 2, 0, 5);
  too_many.groups.push_back({1, -1, static_cast<int>(too_many.rows.size()), 7});
  for (int k = 0; k < 7; ++k) too_many.rows.push_back(random_row(rng, false, 3, 5));
  EXPECT_FALSE(solver.solve(too_many.bodies, too_many.groups, too_many.rows, kH));
}

}  // namespace
}  // namespace ssl::standin
