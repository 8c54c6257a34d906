#include "server_bridge/standin/physics/tree_constraint_solver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace ssl::standin {

namespace {

Vector6d times_inverse_mass(const SolverBody& b, const Vector6d& f, const Eigen::Matrix3d& inverse_inertia) {
  Vector6d out;
  out.head<3>() = f.head<3>() / b.mass_kg;
  out.tail<3>() = inverse_inertia * f.tail<3>();
  return out;
}

Vector6d times_mass(const SolverBody& b, const Vector6d& a) {
  Vector6d out;
  out.head<3>() = a.head<3>() * b.mass_kg;
  out.tail<3>() = b.inertia * a.tail<3>();
  return out;
}

double row_times(const ConstraintRow& r, const std::vector<Vector6d>& a) {
  double s = 0;
  if (r.body1 >= 0) s += r.j1.dot(a[static_cast<std::size_t>(r.body1)]);
  if (r.body2 >= 0) s += r.j2.dot(a[static_cast<std::size_t>(r.body2)]);
  return s;
}

// The inverse of a symmetric definite block; `sign` -1 for a negative definite one.
template <int N>
Eigen::Matrix<double, N, N> definite_inverse(const Eigen::Matrix<double, N, N>& m, double sign) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(sign * m);
  return sign * llt.solve(Eigen::Matrix<double, N, N>::Identity());
}

}  // namespace

void TreeConstraintSolver::factor(const std::vector<SolverBody>& bodies, const std::vector<TreeJoint>& joints,
                                  double h) {
  nb_ = static_cast<int>(bodies.size());
  const std::size_t nb = bodies.size(), nj = joints.size();
  body_children_.assign(nb, {});
  body_parent_joint_.assign(nb, -1);
  for (std::size_t j = 0; j < nj; ++j) {
    body_parent_joint_[static_cast<std::size_t>(joints[j].child)] = static_cast<int>(j);
    body_children_[static_cast<std::size_t>(joints[j].parent)].push_back(static_cast<int>(j));
  }
  // Breadth first from every root, then reversed: each node comes before its parent.
  order_.clear();
  for (std::size_t b = 0; b < nb; ++b) {
    if (body_parent_joint_[b] >= 0) continue;
    const std::size_t start = order_.size();
    order_.push_back(static_cast<int>(b));
    for (std::size_t i = start; i < order_.size(); ++i) {
      const int node = order_[i];
      if (node < nb_) {
        for (int j : body_children_[static_cast<std::size_t>(node)]) order_.push_back(nb_ + j);
      } else {
        order_.push_back(joints[static_cast<std::size_t>(node - nb_)].child);
      }
    }
  }
  std::reverse(order_.begin(), order_.end());
  body_dinv_.resize(nb);
  joint_dinv_.resize(nj);
  for (int node : order_) {
    if (node < nb_) {
      const auto& b = bodies[static_cast<std::size_t>(node)];
      Matrix6d d = Matrix6d::Zero();
      d.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * b.mass_kg;
      d.bottomRightCorner<3, 3>() = b.inertia;
      for (int j : body_children_[static_cast<std::size_t>(node)]) {
        const auto& jp = joints[static_cast<std::size_t>(j)].j_parent;
        d -= jp.transpose() * joint_dinv_[static_cast<std::size_t>(j)] * jp;
      }
      body_dinv_[static_cast<std::size_t>(node)] = definite_inverse<6>(d, 1);
    } else {
      const auto& jt = joints[static_cast<std::size_t>(node - nb_)];
      Matrix5d d = -(jt.cfm / h).asDiagonal().toDenseMatrix();
      d -= jt.j_child * body_dinv_[static_cast<std::size_t>(jt.child)] * jt.j_child.transpose();
      joint_dinv_[static_cast<std::size_t>(node - nb_)] = definite_inverse<5>(d, -1);
    }
  }
}

void TreeConstraintSolver::tree_solve(const std::vector<TreeJoint>& joints) {
  for (int node : order_) {
    if (node < nb_) {
      const auto b = static_cast<std::size_t>(node);
      Vector6d y = body_rhs_[b];
      for (int j : body_children_[b]) {
        y -= joints[static_cast<std::size_t>(j)].j_parent.transpose() * joint_z_[static_cast<std::size_t>(j)];
      }
      body_z_[b] = body_dinv_[b] * y;
    } else {
      const auto j = static_cast<std::size_t>(node - nb_);
      const Vector5d y =
          joint_rhs_[j] - joints[j].j_child * body_z_[static_cast<std::size_t>(joints[j].child)];
      joint_z_[j] = joint_dinv_[j] * y;
    }
  }
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    const int node = *it;
    if (node < nb_) {
      const auto b = static_cast<std::size_t>(node);
      const int j = body_parent_joint_[b];
      a_[b] = body_z_[b];
      if (j >= 0) {
        a_[b] -= body_dinv_[b] * joints[static_cast<std::size_t>(j)].j_child.transpose() *
                 joint_x_[static_cast<std::size_t>(j)];
      }
    } else {
      const auto j = static_cast<std::size_t>(node - nb_);
      joint_x_[j] =
          joint_z_[j] - joint_dinv_[j] * joints[j].j_parent * a_[static_cast<std::size_t>(joints[j].parent)];
    }
  }
}

bool TreeConstraintSolver::solve(const std::vector<SolverBody>& bodies, const std::vector<TreeJoint>& joints,
                                 const std::vector<ConstraintRow>& rows, double h) {
  const std::size_t nb = bodies.size(), nj = joints.size(), k = rows.size();
  factor(bodies, joints, h);
  body_rhs_.assign(nb, Vector6d::Zero());
  body_z_.resize(nb);
  a_.resize(nb);
  joint_rhs_.resize(nj);
  joint_z_.resize(nj);
  joint_x_.resize(nj);
  u_.resize(nb);
  a0_.resize(nb);
  force_.resize(nb);
  // u: the velocity each body would reach unconstrained, over h (ODE's v/h + M^-1 fe).
  std::vector<Eigen::Matrix3d> inverse_inertia(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    inverse_inertia[b] = bodies[b].inertia.inverse();
    u_[b] = bodies[b].velocity / h + times_inverse_mass(bodies[b], bodies[b].force, inverse_inertia[b]);
  }
  // The tree's rows alone: J (u + delta) = c/h - cfm/h lambda.
  for (std::size_t j = 0; j < nj; ++j) {
    const auto& jt = joints[j];
    joint_rhs_[j] = jt.c / h - jt.j_child * u_[static_cast<std::size_t>(jt.child)] -
                    jt.j_parent * u_[static_cast<std::size_t>(jt.parent)];
  }
  tree_solve(joints);
  for (std::size_t b = 0; b < nb; ++b) a0_[b] = u_[b] + a_[b];
  // Each other row's unit lambda, as the bodies feel it through the tree.
  for (auto& j : joint_rhs_) j.setZero();
  response_.resize(k);
  for (std::size_t e = 0; e < k; ++e) {
    const auto& r = rows[e];
    if (r.body1 >= 0) body_rhs_[static_cast<std::size_t>(r.body1)] = r.j1;
    if (r.body2 >= 0) body_rhs_[static_cast<std::size_t>(r.body2)] = r.j2;
    tree_solve(joints);
    response_[e] = a_;
    if (r.body1 >= 0) body_rhs_[static_cast<std::size_t>(r.body1)].setZero();
    if (r.body2 >= 0) body_rhs_[static_cast<std::size_t>(r.body2)].setZero();
  }
  const int n = static_cast<int>(k);
  s_.resize(n, n);
  b_.resize(n);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t e = 0; e < k; ++e)
      s_(static_cast<int>(i), static_cast<int>(e)) = row_times(rows[i], response_[e]);
    s_(static_cast<int>(i), static_cast<int>(i)) += rows[i].cfm / h;
    b_(static_cast<int>(i)) = rows[i].c / h - row_times(rows[i], a0_);
  }
  // The products above are symmetric only to rounding; the pivoting wants them exact.
  s_ = 0.5 * (s_ + s_.transpose()).eval();
  lambda_.assign(k, 0.0);
  if (!solve_box(n, rows)) return false;
  for (std::size_t b = 0; b < nb; ++b) {
    Vector6d a = a0_[b];
    for (std::size_t e = 0; e < k; ++e) a += lambda_[e] * response_[e][b];
    force_[b] = times_mass(bodies[b], a - u_[b]);
  }
  return true;
}

bool TreeConstraintSolver::solve_box(int n, const std::vector<ConstraintRow>& rows) {
  // Block principal pivoting for the box LCP S x = b + w (Judice and Pires, 1994): every
  // infeasible row changes sides at once while that shrinks the count of infeasible rows, and
  // one row at a time (the last one, Murty's rule, finite for a positive definite S) when not.
  pivots_ = 0;
  if (n == 0) return true;
  state_.assign(static_cast<std::size_t>(n), 0);
  x_.resize(n);
  w_.resize(n);
  std::vector<int> free_rows;
  Eigen::MatrixXd sff;
  Eigen::VectorXd rhs;
  int best = n + 1, tries = 3;
  const double scale = 1 + b_.cwiseAbs().maxCoeff();
  const double tol = 1e-11 * scale;
  for (int iteration = 0; iteration < 20 * n + 50; ++iteration) {
    free_rows.clear();
    for (int i = 0; i < n; ++i) {
      const auto& r = rows[static_cast<std::size_t>(i)];
      if (state_[static_cast<std::size_t>(i)] == 0)
        free_rows.push_back(i);
      else
        x_(i) = state_[static_cast<std::size_t>(i)] == 1 ? r.lo : r.hi;
    }
    const int f = static_cast<int>(free_rows.size());
    if (f > 0) {
      sff.resize(f, f);
      rhs.resize(f);
      for (int a = 0; a < f; ++a) {
        double v = b_(free_rows[static_cast<std::size_t>(a)]);
        for (int i = 0; i < n; ++i) {
          if (state_[static_cast<std::size_t>(i)] != 0)
            v -= s_(free_rows[static_cast<std::size_t>(a)], i) * x_(i);
        }
        rhs(a) = v;
        for (int c = 0; c < f; ++c) {
          sff(a, c) = s_(free_rows[static_cast<std::size_t>(a)], free_rows[static_cast<std::size_t>(c)]);
        }
      }
      const Eigen::LLT<Eigen::MatrixXd> llt(sff);
      if (llt.info() != Eigen::Success) return false;
      const Eigen::VectorXd xf = llt.solve(rhs);
      for (int a = 0; a < f; ++a) x_(free_rows[static_cast<std::size_t>(a)]) = xf(a);
    }
    w_ = s_ * x_ - b_;
    int infeasible = 0, last = -1;
    auto bad = [&](int i) {
      const auto& r = rows[static_cast<std::size_t>(i)];
      switch (state_[static_cast<std::size_t>(i)]) {
        case 0:
          return x_(i) < r.lo - tol * std::max(1.0, std::abs(r.lo)) ||
                 x_(i) > r.hi + tol * std::max(1.0, std::abs(r.hi));
        case 1:
          return w_(i) < -tol;
        default:
          return w_(i) > tol;
      }
    };
    for (int i = 0; i < n; ++i) {
      if (bad(i)) {
        ++infeasible;
        last = i;
      }
    }
    if (infeasible == 0) {
      for (int i = 0; i < n; ++i) lambda_[static_cast<std::size_t>(i)] = x_(i);
      return true;
    }
    auto flip = [&](int i) {
      auto& s = state_[static_cast<std::size_t>(i)];
      const auto& r = rows[static_cast<std::size_t>(i)];
      if (s != 0)
        s = 0;
      else
        s = x_(i) < r.lo ? 1 : 2;
      ++pivots_;
    };
    if (infeasible < best) {
      best = infeasible;
      tries = 3;
    }
    if (tries > 0) {
      --tries;
      for (int i = 0; i < n; ++i) {
        if (bad(i)) flip(i);
      }
    } else {
      flip(last);
    }
  }
  return false;
}

}  // namespace ssl::standin
