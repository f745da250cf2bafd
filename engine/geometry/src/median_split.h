// A set of points cut in two at the median across its longest principal axis: how the convex
// decomposition splits a part over its bounds and flat_region_split a flat piece.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace glissade {

// Reorders `indices` (of at least two points; `position(i)` is point i, a Dim-vector) and keeps
// the half below the median along the principal axis of largest spread; returns the other half.
template <int Dim, typename Position>
std::vector<int> splitAtMedian(std::vector<int>* indices, const Position& position) {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  using Matrix = Eigen::Matrix<double, Dim, Dim>;
  Vector mean = Vector::Zero();
  for (int i : *indices) mean += position(i);
  mean /= static_cast<double>(indices->size());
  Matrix scatter = Matrix::Zero();
  for (int i : *indices) scatter += (position(i) - mean) * (position(i) - mean).transpose();
  const Vector axis = Eigen::SelfAdjointEigenSolver<Matrix>(scatter).eigenvectors().col(Dim - 1);
  const auto half = static_cast<std::ptrdiff_t>(indices->size() / 2);
  std::nth_element(indices->begin(), indices->begin() + half, indices->end(),
                   [&](int a, int b) { return axis.dot(position(a)) < axis.dot(position(b)); });
  std::vector<int> upper(indices->begin() + half, indices->end());
  indices->resize(static_cast<std::size_t>(half));
  return upper;
}

}  // namespace glissade
