#include "server_bridge/standin/physics/tree_constraint_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace ssl::standin {

namespace {

// Feasibility is judged to this share of the problem's scale: a robot's rows are redundant (a
// foot's four contacts put twelve rows on six freedoms) and only their cfm keeps them apart, so
// a row sitting exactly at its bound comes out a few parts in 1e9 either side of it.
constexpr double kTolerance = 1e-7;

Vector6d times_mass(const SolverBody& b, const Vector6d& a) {
  Vector6d out;
  out.head<3>() = a.head<3>() * b.mass_kg;
  out.tail<3>() = b.inertia * a.tail<3>();
  return out;
}

}  // namespace

bool TreeConstraintSolver::build_order(const std::vector<SolverBody>& bodies,
                                       const std::vector<ConstraintGroup>& groups) {
  nb_ = static_cast<int>(bodies.size());
  const std::size_t nb = bodies.size();
  body_children_.assign(nb, {});
  body_parent_group_.assign(nb, -1);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& gr = groups[g];
    if (gr.body1 < 0 || gr.body1 >= nb_ || gr.body2 >= nb_ || gr.body1 == gr.body2) return false;
    if (gr.body2 >= 0) {
      if (body_parent_group_[static_cast<std::size_t>(gr.body1)] >= 0) return false;  // not a forest
      body_parent_group_[static_cast<std::size_t>(gr.body1)] = static_cast<int>(g);
      body_children_[static_cast<std::size_t>(gr.body2)].push_back(static_cast<int>(g));
    } else {
      body_children_[static_cast<std::size_t>(gr.body1)].push_back(static_cast<int>(g));
    }
  }
  // Breadth first from every root, then reversed: each node comes before its parent.
  order_.clear();
  for (std::size_t b = 0; b < nb; ++b) {
    if (body_parent_group_[b] >= 0) continue;
    const std::size_t start = order_.size();
    order_.push_back(static_cast<int>(b));
    for (std::size_t i = start; i < order_.size(); ++i) {
      const int node = order_[i];
      if (node < nb_) {
        for (int g : body_children_[static_cast<std::size_t>(node)]) order_.push_back(nb_ + g);
      } else if (groups[static_cast<std::size_t>(node - nb_)].body2 >= 0) {
        order_.push_back(groups[static_cast<std::size_t>(node - nb_)].body1);
      }
    }
  }
  std::reverse(order_.begin(), order_.end());
  return order_.size() == nb + groups.size();  // else a loop of groups with no root
}

void TreeConstraintSolver::solve_free_rows(const std::vector<SolverBody>& bodies,
                                           const std::vector<ConstraintGroup>& groups,
                                           const std::vector<ConstraintRow>& rows, double h) {
  const std::size_t nb = bodies.size(), ng = groups.size();
  // Rows held at a bound push with their bound, as a known force.
  held_force_.assign(nb, Vector6d::Zero());
  for (const auto& gr : groups) {
    for (int k = gr.first_row; k < gr.first_row + gr.rows; ++k) {
      const int s = state_[static_cast<std::size_t>(k)];
      if (s == 0) continue;
      const auto& r = rows[static_cast<std::size_t>(k)];
      const double lambda = s == 1 ? r.lo : r.hi;
      held_force_[static_cast<std::size_t>(gr.body1)] += r.j1 * lambda;
      if (gr.body2 >= 0) held_force_[static_cast<std::size_t>(gr.body2)] += r.j2 * lambda;
    }
  }
  for (std::size_t b = 0; b < nb; ++b) {
    const auto& body = bodies[b];
    const Vector6d f = body.force + held_force_[b];
    u_[b].head<3>() = body.velocity.head<3>() / h + f.head<3>() / body.mass_kg;
    u_[b].tail<3>() = body.velocity.tail<3>() / h + inverse_inertia_[b] * f.tail<3>();
  }
  // The free rows of each group: Jacobian toward the child (body 1 of a tree group) and toward
  // the parent (body 2, or body 1 of a leaf), and their right-hand side c/h - J u.
  for (std::size_t g = 0; g < ng; ++g) {
    const auto& gr = groups[g];
    auto& free = free_[g];
    free.clear();
    for (int k = gr.first_row; k < gr.first_row + gr.rows; ++k) {
      if (state_[static_cast<std::size_t>(k)] == 0) free.push_back(k);
    }
    const int nf = static_cast<int>(free.size());
    j1_[g].setZero();
    j2_[g].setZero();
    group_rhs_[g].setZero();
    for (int i = 0; i < nf; ++i) {
      const auto& r = rows[static_cast<std::size_t>(free[static_cast<std::size_t>(i)])];
      double rhs = r.c / h - r.j1.dot(u_[static_cast<std::size_t>(gr.body1)]);
      if (gr.body2 >= 0) {
        j1_[g].row(i) = r.j1.transpose();
        j2_[g].row(i) = r.j2.transpose();
        rhs -= r.j2.dot(u_[static_cast<std::size_t>(gr.body2)]);
      } else {
        j2_[g].row(i) = r.j1.transpose();  // a leaf hangs from body 1
      }
      group_rhs_[g](i) = rhs;
    }
  }
  // Factor and forward substitution, leaves first.
  for (int node : order_) {
    if (node < nb_) {
      const auto b = static_cast<std::size_t>(node);
      Matrix6d d = Matrix6d::Zero();
      d.topLeftCorner<3, 3>().diagonal().setConstant(bodies[b].mass_kg);
      d.bottomRightCorner<3, 3>() = bodies[b].inertia;
      Vector6d y = Vector6d::Zero();
      for (int gi : body_children_[b]) {
        const auto g = static_cast<std::size_t>(gi);
        if (free_[g].empty()) continue;
        d.noalias() -= j2_[g].transpose() * dinv_j2_[g];
        y.noalias() -= j2_[g].transpose() * group_z_[g];
      }
      body_dinv_[b] = d.llt().solve(Matrix6d::Identity());
      body_z_[b].noalias() = body_dinv_[b] * y;
      const int pg = body_parent_group_[b];
      if (pg >= 0 && !free_[static_cast<std::size_t>(pg)].empty()) {
        body_dinv_j1t_[b].noalias() = body_dinv_[b] * j1_[static_cast<std::size_t>(pg)].transpose();
      }
    } else {
      const auto g = static_cast<std::size_t>(node - nb_);
      const int nf = static_cast<int>(free_[g].size());
      if (nf == 0) continue;
      const auto& gr = groups[g];
      GroupSquare d = GroupSquare::Identity();
      for (int i = 0; i < nf; ++i)
        d(i, i) = rows[static_cast<std::size_t>(free_[g][static_cast<std::size_t>(i)])].cfm / h;
      GroupVector y = group_rhs_[g];
      if (gr.body2 >= 0) {
        const auto c = static_cast<std::size_t>(gr.body1);
        d.noalias() += j1_[g] * body_dinv_j1t_[c];
        y.noalias() -= j1_[g] * body_z_[c];
      }
      // The group's block is -(cfm/h + J D^-1 J^T): negative definite.
      group_dinv_[g] = -d.llt().solve(GroupSquare::Identity());
      dinv_j2_[g].noalias() = group_dinv_[g] * j2_[g];
      group_z_[g].noalias() = group_dinv_[g] * y;
    }
  }
  // Back substitution, root first: body accelerations a and the free rows' lambda = -x.
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    const int node = *it;
    if (node < nb_) {
      const auto b = static_cast<std::size_t>(node);
      Vector6d delta = body_z_[b];
      const int pg = body_parent_group_[b];
      if (pg >= 0 && !free_[static_cast<std::size_t>(pg)].empty()) {
        delta.noalias() -= body_dinv_j1t_[b] * group_x_[static_cast<std::size_t>(pg)];
      }
      a_[b] = u_[b] + delta;
      force_[b] = times_mass(bodies[b], delta) + held_force_[b];
    } else {
      const auto g = static_cast<std::size_t>(node - nb_);
      if (free_[g].empty()) continue;
      const auto& gr = groups[g];
      const auto parent = static_cast<std::size_t>(gr.body2 >= 0 ? gr.body2 : gr.body1);
      group_x_[g] = group_z_[g];
      group_x_[g].noalias() -= dinv_j2_[g] * (a_[parent] - u_[parent]);
      for (std::size_t i = 0; i < free_[g].size(); ++i) {
        lambda_[static_cast<std::size_t>(free_[g][i])] = -group_x_[g](static_cast<int>(i));
      }
    }
  }
}

bool TreeConstraintSolver::solve(const std::vector<SolverBody>& bodies,
                                 const std::vector<ConstraintGroup>& groups,
                                 const std::vector<ConstraintRow>& rows, double h) {
  const std::size_t nb = bodies.size(), ng = groups.size(), n = rows.size();
  for (const auto& gr : groups) {
    if (gr.rows > kMaxGroupRows || gr.rows < 0) return false;
  }
  if (!build_order(bodies, groups)) return false;
  free_.resize(ng);
  j1_.resize(ng);
  j2_.resize(ng);
  group_dinv_.resize(ng);
  dinv_j2_.resize(ng);
  group_rhs_.resize(ng);
  group_z_.resize(ng);
  group_x_.resize(ng);
  body_dinv_.resize(nb);
  body_dinv_j1t_.resize(nb);
  body_z_.resize(nb);
  a_.resize(nb);
  u_.resize(nb);
  force_.resize(nb);
  inverse_inertia_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) inverse_inertia_[b] = bodies[b].inertia.inverse();
  lambda_.assign(n, 0.0);
  state_.assign(n, 0);
  // Block principal pivoting: every infeasible row changes sides at once while that shrinks the
  // count of infeasible rows, else one row at a time (the last one: Murty's rule, which ends
  // for a positive definite A).
  double scale = 1;
  for (const auto& r : rows) scale = std::max(scale, std::abs(r.c) / h);
  for (const auto& b : bodies) scale = std::max(scale, b.velocity.cwiseAbs().maxCoeff() / h);
  const double tol_w = kTolerance * scale;
  int best = static_cast<int>(n) + 1, tries = 3;
  factorizations_ = 0;
  for (std::size_t iteration = 0; iteration < 20 * n + 50; ++iteration) {
    solve_free_rows(bodies, groups, rows, h);
    ++factorizations_;
    int infeasible = 0, last = -1;
    auto& bad = bad_;
    bad.assign(n, 0);
    for (const auto& gr : groups) {
      for (int k = gr.first_row; k < gr.first_row + gr.rows; ++k) {
        const auto i = static_cast<std::size_t>(k);
        const auto& r = rows[i];
        const int s = state_[i];
        bool wrong;
        if (s == 0) {
          wrong = lambda_[i] < r.lo - kTolerance * std::max(1.0, std::abs(r.lo)) ||
                  lambda_[i] > r.hi + kTolerance * std::max(1.0, std::abs(r.hi));
        } else {
          lambda_[i] = s == 1 ? r.lo : r.hi;
          double w = r.j1.dot(a_[static_cast<std::size_t>(gr.body1)]) + r.cfm / h * lambda_[i] - r.c / h;
          if (gr.body2 >= 0) w += r.j2.dot(a_[static_cast<std::size_t>(gr.body2)]);
          wrong = s == 1 ? w < -tol_w : w > tol_w;
        }
        if (wrong) {
          bad[i] = 1;
          ++infeasible;
          last = k;
        }
      }
    }
    if (infeasible == 0) {
      // Forces come from the body accelerations (M delta plus the held rows), which the tree
      // determines well even where rows over-constrain a body and their split between those
      // rows (the lambdas) is decided by cfm alone.
      return std::all_of(force_.begin(), force_.end(), [](const Vector6d& f) { return f.allFinite(); });
    }
    auto flip = [&](std::size_t i) {
      const auto& r = rows[i];
      state_[i] = state_[i] != 0 ? 0 : (lambda_[i] < r.lo ? 1 : 2);
    };
    if (infeasible < best) {
      best = infeasible;
      tries = 3;
    }
    if (tries > 0) {
      --tries;
      for (std::size_t i = 0; i < n; ++i) {
        if (bad[i]) flip(i);
      }
    } else {
      flip(static_cast<std::size_t>(last));
    }
  }
  return false;
}

}  // namespace ssl::standin
