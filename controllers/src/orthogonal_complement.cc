#include "glissade/controllers/orthogonal_complement.h"

namespace glissade {
namespace {

using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxTaskDim, 1>;

// Modified Gram-Schmidt of one more column v against the `rank` orthonormal columns of G: each
// projection subtracted from the updated vector in turn, and a second pass that restores the
// orthogonality lost to rounding when the columns are nearly dependent. `r`, if given, adds up
// v's coordinates on those columns.
void orthogonalise(const Eigen::Matrix<double, kMaxTaskDim, kMaxTaskDim>& G, int rank, int dim,
                   Column* v, double* r = nullptr) {
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 0; j < rank; ++j) {
      const double c = G.col(j).head(dim).dot(*v);
      if (r != nullptr) r[j] += c;
      *v -= c * G.col(j).head(dim);
    }
  }
}

// The orthonormal basis that modified Gram-Schmidt (two passes) makes of a set of normals, in
// their order: normal kept[j] = sum_{b <= j} R(b, j) Q.col(b). A normal within `tolerance` of
// the span of those before it (relative to its norm) is skipped.
struct NormalsBasis {
  Eigen::Matrix<double, kMaxTaskDim, kMaxTaskDim> Q;
  Eigen::Matrix<double, kMaxTaskDim, kMaxTaskDim> R;  // upper triangle, rank x rank
  int kept[kMaxTaskDim] = {};                          // index of each independent normal
  int rank = 0;
};

// `normals` holds `count` column vectors of dimension `dim`. Returns the rank.
int normalsBasis(const double* normals, int dim, int count, NormalsBasis* basis,
                 double tolerance = 1e-9) {
  basis->rank = 0;
  for (int k = 0; k < count && basis->rank < dim; ++k) {
    Column v = Eigen::Map<const Eigen::VectorXd>(normals + static_cast<std::ptrdiff_t>(k) * dim, dim);
    const double norm0 = v.norm();
    if (norm0 <= 0.0) continue;
    double r[kMaxTaskDim] = {};
    orthogonalise(basis->Q, basis->rank, dim, &v, r);
    const double norm = v.norm();
    if (norm <= tolerance * norm0) continue;  // linearly dependent: nothing of its own
    const int j = basis->rank++;
    basis->Q.col(j).head(dim) = v / norm;
    for (int b = 0; b < j; ++b) basis->R(b, j) = r[b];
    basis->R(j, j) = norm;
    basis->kept[j] = k;
  }
  return basis->rank;
}

}  // namespace

int orthogonalComplement(const double* normals, int dim, int count, SlidingBasis* basis,
                         double tolerance) {
  // the normals first, then the identity's columns against everything found so far
  NormalsBasis span;
  int rank = normalsBasis(normals, dim, count, &span, tolerance);
  int complement = 0;
  basis->resize(dim, dim);
  for (int k = 0; k < dim && rank < dim; ++k) {
    Column v = Column::Unit(dim, k);
    orthogonalise(span.Q, rank, dim, &v);
    const double norm = v.norm();
    if (norm <= tolerance) continue;  // in the span already: a zero column of U
    span.Q.col(rank).head(dim) = v / norm;
    basis->col(complement++) = span.Q.col(rank).head(dim);
    ++rank;
  }
  basis->conservativeResize(dim, complement);
  return complement;
}

VectorT projectOnComplement(const double* normals, int dim, int count, const VectorT& v) {
  if (count == 0) return v;
  NormalsBasis span;
  const int rank = normalsBasis(normals, dim, count, &span);
  if (rank == dim) return VectorT::Zero(dim);  // nothing left to slide along
  // U U^T v = v - Q Q^T v: U's columns and Q's together are an orthonormal basis of the space
  Column out = v;
  orthogonalise(span.Q, rank, dim, &out);
  return out;
}

int minimumNormCorrection(const double* normals, int dim, int count, const double* gaps,
                          VectorT* delta, double tolerance) {
  NormalsBasis span;
  const int rank = normalsBasis(normals, dim, count, &span, tolerance);
  // normal_k . delta = sum_{b <= j} R_bj y_b = gaps[k] for the j-th independent normal k:
  // forward substitution
  double y[kMaxTaskDim];
  delta->setZero(dim);
  for (int j = 0; j < rank; ++j) {
    double known = 0.0;
    for (int b = 0; b < j; ++b) known += span.R(b, j) * y[b];
    y[j] = (gaps[span.kept[j]] - known) / span.R(j, j);
  }
  for (int b = 0; b < rank; ++b) *delta += y[b] * span.Q.col(b).head(dim);
  return rank;
}

}  // namespace glissade
