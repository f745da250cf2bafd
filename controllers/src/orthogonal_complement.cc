#include "glissade/controllers/orthogonal_complement.h"

namespace glissade {

int orthogonalComplement(const double* normals, int dim, int count, SlidingBasis* basis,
                         double tolerance) {
  // the orthonormal vectors found so far, first from the normals then from the identity
  Eigen::Matrix<double, kMaxTaskDim, kMaxTaskDim> G;
  int rank = 0;
  int complement = 0;
  basis->resize(dim, dim);
  const int total = count + dim;
  for (int k = 0; k < total && rank < dim; ++k) {
    // column k of V = [M I]
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTaskDim, 1> v(dim);
    const bool from_identity = k >= count;
    if (from_identity) {
      v.setZero();
      v[k - count] = 1.0;
    } else {
      v = Eigen::Map<const Eigen::VectorXd>(normals + static_cast<std::ptrdiff_t>(k) * dim, dim);
    }
    const double norm0 = v.norm();
    if (norm0 <= 0.0) continue;
    // modified Gram-Schmidt: subtract each projection from the updated vector in turn; a
    // second pass restores orthogonality lost to rounding when columns are nearly dependent
    for (int pass = 0; pass < 2; ++pass) {
      for (int j = 0; j < rank; ++j) v -= G.col(j).head(dim).dot(v) * G.col(j).head(dim);
    }
    const double norm = v.norm();
    if (norm <= tolerance * norm0) continue;  // linearly dependent: a zero column of U
    G.col(rank).head(dim) = v / norm;
    if (from_identity) basis->col(complement++) = G.col(rank).head(dim);
    ++rank;
  }
  basis->conservativeResize(dim, complement);
  return complement;
}

}  // namespace glissade
