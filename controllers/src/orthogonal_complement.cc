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

int minimumNormCorrection(const double* normals, int dim, int count, const double* gaps,
                          VectorT* delta, double tolerance) {
  Eigen::Matrix<double, kMaxTaskDim, kMaxTaskDim> Q;  // q_b as columns
  double y[kMaxTaskDim];
  int rank = 0;
  delta->setZero(dim);
  for (int k = 0; k < count && rank < dim; ++k) {
    const auto n = Eigen::Map<const Eigen::VectorXd>(normals + static_cast<std::ptrdiff_t>(k) * dim, dim);
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTaskDim, 1> v = n;
    const double norm0 = v.norm();
    if (norm0 <= 0.0) continue;
    double r[kMaxTaskDim] = {};  // R_bk, b < rank: n's coordinates on the q_b
    for (int pass = 0; pass < 2; ++pass) {
      for (int b = 0; b < rank; ++b) {
        const double c = Q.col(b).head(dim).dot(v);
        r[b] += c;
        v -= c * Q.col(b).head(dim);
      }
    }
    const double norm = v.norm();
    if (norm <= tolerance * norm0) continue;  // dependent: no equation of its own
    Q.col(rank).head(dim) = v / norm;
    // n . delta = sum_{b < rank} r_b y_b + norm y_rank = gaps[k]
    double known = 0.0;
    for (int b = 0; b < rank; ++b) known += r[b] * y[b];
    y[rank] = (gaps[k] - known) / norm;
    ++rank;
  }
  for (int b = 0; b < rank; ++b) *delta += y[b] * Q.col(b).head(dim);
  return rank;
}

}  // namespace glissade
