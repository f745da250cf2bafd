#include "glissade/controllers/nnls.h"

#include <Eigen/QR>

namespace glissade {
namespace {

using PassiveMatrix = NnlsMatrix;
using Flags = std::array<bool, kMaxLimitations>;

// Least squares on the passive columns: z_P = argmin |A_P z - b|, z zero elsewhere, and its
// residual r = b - A z. The residual is formed as the part of b orthogonal to range(A_P), through
// the orthonormal factor of the decomposition: with nearly parallel columns z is large and
// cancels, and b - A z would carry rounding errors of order eps |A| |z| into the gradient.
void solvePassive(const NnlsMatrix& A, const VectorT& b, const Flags& passive, NnlsVector* z,
                  VectorT* r) {
  const int m = static_cast<int>(A.rows());
  const int n = static_cast<int>(A.cols());
  std::array<int, kMaxLimitations> idx{};
  int k = 0;
  for (int j = 0; j < n; ++j) {
    if (passive[j]) idx[k++] = j;
  }
  z->setZero(n);
  if (k == 0) {
    *r = b;
    return;
  }
  PassiveMatrix Ap(m, k);
  for (int j = 0; j < k; ++j) Ap.col(j) = A.col(idx[j]);
  const Eigen::CompleteOrthogonalDecomposition<PassiveMatrix> cod(Ap);
  const NnlsVector zp = cod.solve(b);
  for (int j = 0; j < k; ++j) (*z)[idx[j]] = zp[j];
  *r = cod.householderQ().adjoint() * b;
  r->head(cod.rank()).setZero();
  r->applyOnTheLeft(cod.householderQ());
}

}  // namespace

int solveNnls(const NnlsMatrix& A, const VectorT& b, NnlsVector* x, int max_iterations) {
  const int n = static_cast<int>(A.cols());
  x->setZero(n);
  Flags passive{};
  // a gradient component under tol is zero to working precision (relative: scale invariant)
  const double tol = 1e-12 * (n > 0 ? A.cwiseAbs().maxCoeff() : 0.0) * b.norm();
  NnlsVector z(n);
  VectorT r = b;  // the residual b - A x of the current x
  VectorT r_new = b;
  for (int iter = 0; iter < max_iterations; ++iter) {
    // gradient of -1/2 |Ax - b|^2
    const NnlsVector w = A.transpose() * r;
    // candidates rejected at this x: numerically in the span of the passive columns
    Flags rejected{};
    int best = -1;
    for (;;) {
      best = -1;
      double best_w = tol;
      for (int j = 0; j < n; ++j) {
        if (!passive[j] && !rejected[j] && w[j] > best_w) {
          best_w = w[j];
          best = j;
        }
      }
      if (best < 0) return iter;  // KKT conditions hold
      passive[best] = true;
      solvePassive(A, b, passive, &z, &r_new);
      // Lawson-Hanson: in exact arithmetic the entering coefficient is positive. If rounding
      // makes it not (the column is, to working precision, in the span of the passive columns),
      // reject the column at this x and try the next: taking it would step by zero, drop it
      // again and cycle up to the iteration cap.
      if (z[best] > 0.0) break;
      passive[best] = false;
      rejected[best] = true;
    }
    // inner loop: move from x towards the passive solution z, as far as x stays >= 0; the
    // passive coefficient that reaches zero first leaves. Each round removes one column, so
    // at most n rounds run before z is feasible (an empty passive set gives z = 0).
    for (int inner = 0; inner <= n; ++inner) {
      if (inner > 0) solvePassive(A, b, passive, &z, &r_new);
      int limiting = -1;
      double alpha = 1.0;
      for (int j = 0; j < n; ++j) {
        if (passive[j] && z[j] <= 0.0) {
          const double denom = (*x)[j] - z[j];
          const double a = denom > 0.0 ? (*x)[j] / denom : 0.0;
          if (limiting < 0 || a < alpha) {
            alpha = a;
            limiting = j;
          }
        }
      }
      if (limiting < 0) break;  // z is feasible
      *x += alpha * (z - *x);
      (*x)[limiting] = 0.0;
      passive[limiting] = false;
      for (int j = 0; j < n; ++j) {
        if (passive[j] && (*x)[j] <= 0.0) {
          passive[j] = false;
          (*x)[j] = 0.0;
        }
      }
    }
    *x = z;
    r = r_new;
  }
  return -1;
}

}  // namespace glissade
