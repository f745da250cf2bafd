#include "glissade/controllers/nnls.h"

#include <Eigen/QR>

namespace glissade {
namespace {

using PassiveMatrix = NnlsMatrix;

// Least squares on the passive columns: z_P = argmin |A_P z - b|, z zero elsewhere.
void solvePassive(const NnlsMatrix& A, const VectorT& b, const std::array<bool, kMaxLimitations>& passive,
                  NnlsVector* z) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  std::array<int, kMaxLimitations> idx{};
  int k = 0;
  for (int j = 0; j < n; ++j) {
    if (passive[j]) idx[k++] = j;
  }
  PassiveMatrix Ap(m, k);
  for (int j = 0; j < k; ++j) Ap.col(j) = A.col(idx[j]);
  Eigen::CompleteOrthogonalDecomposition<PassiveMatrix> cod(Ap);
  const NnlsVector zp = cod.solve(b);
  z->setZero(n);
  for (int j = 0; j < k; ++j) (*z)[idx[j]] = zp[j];
}

}  // namespace

int solveNnls(const NnlsMatrix& A, const VectorT& b, NnlsVector* x, int max_iterations) {
  const int n = static_cast<int>(A.cols());
  x->setZero(n);
  std::array<bool, kMaxLimitations> passive{};
  const double tol = 1e-12 * std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.norm());
  NnlsVector z(n);
  for (int iter = 0; iter < max_iterations; ++iter) {
    // gradient of -1/2 |Ax - b|^2
    const NnlsVector w = A.transpose() * (b - A * *x);
    int best = -1;
    double best_w = tol;
    for (int j = 0; j < n; ++j) {
      if (!passive[j] && w[j] > best_w) {
        best_w = w[j];
        best = j;
      }
    }
    if (best < 0) return iter;  // KKT conditions hold
    passive[best] = true;
    // inner loop: keep the passive solution feasible
    for (int inner = 0; inner < n + 1; ++inner) {
      solvePassive(A, b, passive, &z);
      bool feasible = true;
      for (int j = 0; j < n; ++j) feasible = feasible && (!passive[j] || z[j] > 0.0);
      if (feasible) break;
      double alpha = 1.0;
      for (int j = 0; j < n; ++j) {
        if (passive[j] && z[j] <= 0.0) {
          const double denom = (*x)[j] - z[j];
          if (denom > 0.0) alpha = std::min(alpha, (*x)[j] / denom);
        }
      }
      *x += alpha * (z - *x);
      for (int j = 0; j < n; ++j) {
        if (passive[j] && (*x)[j] <= 1e-15) {
          passive[j] = false;
          (*x)[j] = 0.0;
        }
      }
    }
    *x = z;
    for (int j = 0; j < n; ++j) {
      if ((*x)[j] < 0.0) (*x)[j] = 0.0;
    }
  }
  return -1;
}

}  // namespace glissade
