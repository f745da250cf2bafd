#include "glissade/controllers/sliding_filter.h"

#include "glissade/controllers/orthogonal_complement.h"

namespace glissade {
namespace {

// One sub-space (the whole task space, or its translational or rotational half) with the
// limitations active in it.
struct SubspaceProjection {
  int offset = 0;  // first component of the sub-space
  int dim = 0;     // its dimension
  double normals[kMaxTaskDim * kMaxLimitations];  // `count` columns of `dim`, contiguous
  int count = 0;

  // Adds the part of normal n in this sub-space (skipped if it vanishes there).
  void add(const VectorT& n) {
    const auto part = n.segment(offset, dim);
    const double norm = part.norm();
    if (norm < 1e-12) return;
    Eigen::Map<Eigen::VectorXd>(normals + static_cast<std::ptrdiff_t>(count) * dim, dim) =
        part / norm;
    ++count;
  }
  // Projects the sub-space part of v on the complement of the active normals.
  void apply(const VectorT& v, VectorT* out) const {
    VectorT part = v.segment(offset, dim);
    out->segment(offset, dim) = projectOnComplement(normals, dim, count, part);
  }
};

}  // namespace

bool correctForRates(const LimitationSet& set, const int* indices, int count, VectorT* v) {
  bool moving = false;
  for (int a = 0; a < count; ++a) moving = moving || set[indices[a]].rate != 0.0;
  if (!moving) return false;
  // minimum-norm delta with N^T (v + delta) = rates, N the normals as columns
  const int dim = static_cast<int>(v->size());
  double normals[kMaxTaskDim * kMaxLimitations];
  double gaps[kMaxLimitations];
  for (int a = 0; a < count; ++a) {
    const Limitation& l = set[indices[a]];
    Eigen::Map<Eigen::VectorXd>(normals + static_cast<std::ptrdiff_t>(a) * dim, dim) = l.normal;
    gaps[a] = l.rate - l.normal.dot(*v);
  }
  VectorT delta;
  minimumNormCorrection(normals, dim, count, gaps, &delta);
  if (!delta.allFinite()) return false;
  *v += delta;
  return true;
}

SlidingFilter::SlidingFilter(int task_dim, SlidingVariant variant, SlidingParameters params)
    : task_dim_(task_dim), variant_(variant), params_(params) {}

FilterStatus SlidingFilter::update(const FilterInput& input, FilterOutput* output) const {
  const LimitationSet& set = *input.limitations;
  const VectorT& v_user = input.v_user;
  const double tol = commandTolerance(input, params_.tolerance);
  output->v_filtered = v_user;
  output->active_count = 0;
  output->iterations = 0;

  // TT-RR splits a twist into its translational and rotational halves
  const bool split = variant_ == SlidingVariant::kTtRr && task_dim_ == 6;
  SubspaceProjection parts[2];
  const int n_parts = split ? 2 : 1;
  parts[0].offset = 0;
  parts[0].dim = split ? 3 : task_dim_;
  parts[1].offset = 3;
  parts[1].dim = 3;

  // membership of each limitation in each half, and in the reported active list
  std::array<bool, kMaxLimitations> in_part[2] = {};
  std::array<bool, kMaxLimitations> reported{};
  VectorT v = v_user;
  // each round adds at least one (limitation, half) pair, so 2 count + 1 rounds suffice
  for (int round = 0; round <= 2 * set.count; ++round) {
    bool added = false;
    for (int i = 0; i < set.count; ++i) {
      if (!movesInto(set[i], v, tol)) continue;
      for (int p = 0; p < n_parts; ++p) {
        if (in_part[p][i]) continue;
        // in TT-RR a limitation constrains the halves that the current output moves into
        const auto n_part = set[i].normal.segment(parts[p].offset, parts[p].dim);
        const auto v_part = v.segment(parts[p].offset, parts[p].dim);
        if (split && !(n_part.dot(v_part) < -0.5 * tol)) continue;
        in_part[p][i] = true;
        parts[p].add(set[i].normal);
        added = true;
      }
      if (!reported[i]) {
        // (a moving limitation may be violated by its rate alone, with no half moving into it)
        reported[i] = true;
        added = true;
        output->active[output->active_count++] = i;
      }
    }
    if (!added) break;
    ++output->iterations;
    for (int p = 0; p < n_parts; ++p) parts[p].apply(v_user, &v);
    // moving obstacles: meet their rates on the active limitations
    correctForRates(set, output->active.data(), output->active_count, &v);
  }
  holdStillIfMovingInto(set, tol, &v);
  output->v_filtered = v;
  output->status = classifyOutput(v_user, v, output->active_count, params_.stuck_ratio);
  return output->status;
}

}  // namespace glissade
