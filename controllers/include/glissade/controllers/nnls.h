// Non-negative least squares (Lawson-Hanson), fixed capacity, no allocation.
#pragma once

#include "glissade/controllers/limitation.h"

namespace glissade {

// Columns of the NNLS matrix: task dim rows, up to kMaxLimitations columns.
using NnlsMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                 kMaxTaskDim, kMaxLimitations>;
using NnlsVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxLimitations, 1>;

// Solves min |A x - b|^2 subject to x >= 0 (A: m x n, m <= kMaxTaskDim). Returns the number of
// outer iterations, or -1 if it stopped at the iteration cap (x is then feasible but may not be
// optimal).
int solveNnls(const NnlsMatrix& A, const VectorT& b, NnlsVector* x, int max_iterations = 200);

}  // namespace glissade
