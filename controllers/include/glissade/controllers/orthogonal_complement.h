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

}  // namespace glissade
