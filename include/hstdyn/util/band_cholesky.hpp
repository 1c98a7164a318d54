#pragma once
/// @file
/// The Cholesky factor L Lᵀ = A of a symmetric positive-definite band matrix of half-bandwidth b,
/// stored by rows of L's band, and the solve of A x = y in place without allocating: a flexible
/// rail's mass matrix is factored once and solved at every right-hand side (Eigen has no band solver;
/// this is LAPACK's dpbtrf/dpbtrs in a few lines).

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

namespace hstdyn {

class BandCholesky {
 public:
  BandCholesky() = default;
  /// Factors the band of A (only |i − j| ≤ b is read); throws std::invalid_argument when A is not
  /// positive definite.
  BandCholesky(const Eigen::MatrixXd& A, int b) : n_(static_cast<int>(A.rows())), b_(b) {
    L_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(b_ + 1), 0.0);
    for (int i = 0; i < n_; ++i)
      for (int j = std::max(0, i - b_); j <= i; ++j) {
        double s = A(i, j);
        for (int k = std::max(0, i - b_); k < j; ++k) s -= at(i, k) * at(j, k);
        if (i == j) {
          if (!(s > 0)) throw std::invalid_argument("band matrix is not positive definite");
          at(i, i) = std::sqrt(s);
        } else {
          at(i, j) = s / at(j, j);
        }
      }
  }
  int size() const { return n_; }
  /// x ← A⁻¹ x, x of length size().
  void solve(double* x) const {
    for (int i = 0; i < n_; ++i) {
      double s = x[i];
      for (int k = std::max(0, i - b_); k < i; ++k) s -= at(i, k) * x[k];
      x[i] = s / at(i, i);
    }
    for (int i = n_ - 1; i >= 0; --i) {
      double s = x[i];
      for (int k = i + 1; k <= std::min(n_ - 1, i + b_); ++k) s -= at(k, i) * x[k];
      x[i] = s / at(i, i);
    }
  }

 private:
  // L(i, j), j ∈ [i − b, i], at row i's band.
  double& at(int i, int j) { return L_[static_cast<std::size_t>(i) * static_cast<std::size_t>(b_ + 1) + static_cast<std::size_t>(i - j)]; }
  double at(int i, int j) const { return L_[static_cast<std::size_t>(i) * static_cast<std::size_t>(b_ + 1) + static_cast<std::size_t>(i - j)]; }
  int n_ = 0, b_ = 0;
  std::vector<double> L_;
};

}  // namespace hstdyn
