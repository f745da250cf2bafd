// Vectors written out or drawn at random, random projection problems and a one-call QpFilter
// run, shared by the controllers' tests.
#pragma once

#include <initializer_list>
#include <memory>
#include <random>
#include <vector>

#include "glissade/controllers/qp_filter.h"

namespace glissade::testing {

// A vector with these entries.
inline VectorT vec(std::initializer_list<double> values) {
  VectorT v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

// A vector of standard normal entries.
inline VectorT randomVector(std::mt19937& rng, int dim) {
  std::normal_distribution<double> g;
  VectorT v(dim);
  for (int i = 0; i < dim; ++i) v[i] = g(rng);
  return v;
}

// A uniformly random unit vector.
inline VectorT randomUnit(std::mt19937& rng, int dim) {
  VectorT v = randomVector(rng, dim);
  return v / v.norm();
}

// A limitation set with these normals. The set is large (kMaxLimitations entries): it is kept
// off the stack.
inline std::unique_ptr<LimitationSet> makeSet(const std::vector<VectorT>& normals) {
  auto set = std::make_unique<LimitationSet>();
  for (std::size_t i = 0; i < normals.size(); ++i) {
    Limitation l;
    l.normal = normals[i];
    l.distance = 0.01 * static_cast<double>(i);
    l.activation_distance = 1.0;
    l.index = static_cast<int>(i);
    set->add(l);
  }
  return set;
}

// What one QpFilter update returned.
struct QpResult {
  FilterStatus status;
  FilterOutput out;
};

// Runs QpFilter once on the command u and these normals.
inline QpResult runQp(int dim, const std::vector<VectorT>& normals, const VectorT& u) {
  const auto set = makeSet(normals);
  FilterInput in;
  in.v_user = u;
  in.limitations = set.get();
  QpResult r;
  r.status = QpFilter(dim).update(in, &r.out);
  return r;
}

}  // namespace glissade::testing
