// A set of points cut in two across one of its principal axes: at the median across the longest
// (how the convex decomposition splits a part over its margin bound and flat_region_split a
// flat piece), or wherever the caller chooses (the decomposition's cut of a part over free
// space).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace glissade {

// The principal axes of the points `indices` (`position(i)` is point i, a Dim-vector): the
// columns, unit, by increasing spread.
template <int Dim, typename Position>
Eigen::Matrix<double, Dim, Dim> principalAxes(const std::vector<int>& indices, const Position& position) {
  using Vector = Eigen::Matrix<double, Dim, 1>;
  using Matrix = Eigen::Matrix<double, Dim, Dim>;
  Vector mean = Vector::Zero();
  for (int i : indices) mean += position(i);
  mean /= static_cast<double>(indices.size());
  Matrix scatter = Matrix::Zero();
  for (int i : indices) scatter += (position(i) - mean) * (position(i) - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Matrix>(scatter).eigenvectors();
}

// Reorders `indices` (of at least two points) and keeps the `fraction` of them (at least one,
// not all) lowest along `axis`; returns the others.
template <int Dim, typename Position>
std::vector<int> splitAlong(std::vector<int>* indices, const Position& position,
                            const Eigen::Matrix<double, Dim, 1>& axis, double fraction) {
  const auto size = static_cast<std::ptrdiff_t>(indices->size());
  const auto kept = std::clamp(static_cast<std::ptrdiff_t>(static_cast<double>(size) * fraction),
                               std::ptrdiff_t{1}, size - 1);
  std::nth_element(indices->begin(), indices->begin() + kept, indices->end(),
                   [&](int a, int b) { return axis.dot(position(a)) < axis.dot(position(b)); });
  std::vector<int> upper(indices->begin() + kept, indices->end());
  indices->resize(static_cast<std::size_t>(kept));
  return upper;
}

// Reorders `indices` (of at least two points) and keeps the half below the median along the
// principal axis of largest spread; returns the other half.
template <int Dim, typename Position>
std::vector<int> splitAtMedian(std::vector<int>* indices, const Position& position) {
  const Eigen::Matrix<double, Dim, Dim> axes = principalAxes<Dim>(*indices, position);
  return splitAlong<Dim>(indices, position, Eigen::Matrix<double, Dim, 1>(axes.col(Dim - 1)), 0.5);
}

}  // namespace glissade
