// The orthogonal complement of a set of limitation normals: the allowed sliding directions.
#pragma once

#include "glissade/kinematics/notation.h"

namespace glissade {

// Up to kMaxTaskDim orthonormal directions, one per column.
using SlidingBasis = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   kMaxTaskDim, kMaxTaskDim>;

// Modified Gram-Schmidt on [M I] (thesis eq. 3.12-3.21). `normals` holds `count` column
// vectors of dimension `dim`. Linearly dependent columns (residual below `tolerance` of their
// original norm) are skipped. On return `basis` (dim x k) holds the orthonormal directions that
// came from the identity block: a basis of the complement of span(normals). Returns k, which is
// dim - rank(M).
int orthogonalComplement(const double* normals, int dim, int count, SlidingBasis* basis,
                         double tolerance = 1e-9);

// v projected on the orthogonal complement of the normals, U U^T v with U as above, computed
// as v - Q Q^T v from the normals' basis alone (the same Gram-Schmidt's first columns): the
// TR-TR step. Zero when the normals span the space.
VectorT projectOnComplement(const double* normals, int dim, int count, const VectorT& v);

// The smallest delta in the normals' span with normal_a . delta = gaps[a]: delta = sum_b y_b q_b
// over the normals' basis, with R^T y = gaps solved by forward substitution. A normal within
// `tolerance` of the span of those before it adds no equation (its gap is met as far as that
// span allows). Returns the rank r.
int minimumNormCorrection(const double* normals, int dim, int count, const double* gaps,
                          VectorT* delta, double tolerance = 1e-9);

}  // namespace glissade
