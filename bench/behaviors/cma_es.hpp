#pragma once
// CMA-ES, (mu/mu_w, lambda) with cumulative step-size adaptation, on the unit cube: the
// optimiser behind the skill tuners (walk, get-up). Candidates are clamped into [0, 1]^n, the
// scale the tuners map their parameter ranges onto.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace ssl::bench {

class CmaEs {
 public:
  CmaEs(Eigen::VectorXd start, double sigma, unsigned seed)
      : n_(start.size()), mean_(std::move(start)), sigma_(sigma), rng_(seed) {
    const double nd = static_cast<double>(n_);
    lambda_ = 4 + static_cast<int>(3 * std::log(nd));
    mu_ = lambda_ / 2;
    w_.resize(mu_);
    for (int i = 0; i < mu_; ++i) w_[i] = std::log(mu_ + 0.5) - std::log(i + 1.0);
    w_ /= w_.sum();
    mueff_ = 1.0 / w_.squaredNorm();
    cs_ = (mueff_ + 2) / (nd + mueff_ + 5);
    ds_ = 1 + 2 * std::max(0.0, std::sqrt((mueff_ - 1) / (nd + 1)) - 1) + cs_;
    cc_ = (4 + mueff_ / nd) / (nd + 4 + 2 * mueff_ / nd);
    c1_ = 2 / ((nd + 1.3) * (nd + 1.3) + mueff_);
    cmu_ = std::min(1 - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((nd + 2) * (nd + 2) + mueff_));
    chi_ = std::sqrt(nd) * (1 - 1 / (4 * nd) + 1 / (21 * nd * nd));
    ps_ = pc_ = Eigen::VectorXd::Zero(n_);
    C_ = Eigen::MatrixXd::Identity(n_, n_);
  }

  int population() const { return lambda_; }
  double sigma() const { return sigma_; }
  const Eigen::VectorXd& mean() const { return mean_; }

  // One generation's candidates.
  std::vector<Eigen::VectorXd> ask() {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C_);
    B_ = eig.eigenvectors();
    D_ = eig.eigenvalues().cwiseMax(1e-12).cwiseSqrt();
    std::normal_distribution<double> gauss;
    std::vector<Eigen::VectorXd> out;
    for (int k = 0; k < lambda_; ++k) {
      Eigen::VectorXd z(n_);
      for (Eigen::Index i = 0; i < n_; ++i) z[i] = gauss(rng_);
      out.push_back((mean_ + sigma_ * (B_ * D_.asDiagonal() * z)).cwiseMax(0.0).cwiseMin(1.0));
    }
    return out;
  }

  // Their scores (higher is better), in the order ask() gave them.
  void tell(const std::vector<Eigen::VectorXd>& xs, const std::vector<double>& scores) {
    std::vector<std::size_t> order(xs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] > scores[b]; });
    const Eigen::VectorXd old = mean_;
    mean_.setZero();
    for (int i = 0; i < mu_; ++i) mean_ += w_[i] * xs[order[static_cast<std::size_t>(i)]];
    const Eigen::MatrixXd invsqrt = B_ * D_.cwiseInverse().asDiagonal() * B_.transpose();
    ++generation_;
    const double nd = static_cast<double>(n_);
    ps_ = (1 - cs_) * ps_ + std::sqrt(cs_ * (2 - cs_) * mueff_) * invsqrt * (mean_ - old) / sigma_;
    const bool hsig = ps_.norm() / std::sqrt(1 - std::pow(1 - cs_, 2 * generation_)) / chi_ < 1.4 + 2 / (nd + 1);
    pc_ = (1 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2 - cc_) * mueff_) : 0.0) * (mean_ - old) / sigma_;
    Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n_, n_);
    for (int i = 0; i < mu_; ++i) {
      const Eigen::VectorXd y = (xs[order[static_cast<std::size_t>(i)]] - old) / sigma_;
      rank_mu += w_[i] * y * y.transpose();
    }
    C_ = (1 - c1_ - cmu_) * C_ + c1_ * (pc_ * pc_.transpose() + (hsig ? 0.0 : cc_ * (2 - cc_)) * C_) + cmu_ * rank_mu;
    sigma_ = std::min(0.5, sigma_ * std::exp((cs_ / ds_) * (ps_.norm() / chi_ - 1)));
  }

 private:
  Eigen::Index n_;
  Eigen::VectorXd mean_;
  double sigma_;
  std::mt19937 rng_;
  int lambda_ = 0, mu_ = 0, generation_ = 0;
  Eigen::VectorXd w_, ps_, pc_, D_;
  Eigen::MatrixXd C_, B_;
  double mueff_ = 0, cs_ = 0, ds_ = 0, cc_ = 0, c1_ = 0, cmu_ = 0, chi_ = 0;
};

}  // namespace ssl::bench
