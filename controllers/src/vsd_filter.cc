#include "glissade/controllers/vsd_filter.h"

namespace glissade {

VsdFilter::VsdFilter(int task_dim, double period, VsdParameters params)
    : task_dim_(task_dim), period_(period), params_(params), v_repulsion_(VectorT::Zero(task_dim)) {}

void VsdFilter::reset() { v_repulsion_.setZero(task_dim_); }

FilterStatus VsdFilter::update(const FilterInput& input, FilterOutput* output) {
  const LimitationSet& set = *input.limitations;
  output->active_count = 0;
  output->iterations = 1;
  // spring forces of the limitations inside their activation zone, carried to the end effector
  VectorT force = VectorT::Zero(task_dim_);
  for (int i = 0; i < set.count; ++i) {
    const double depth = set[i].activation_distance - set[i].distance;
    if (depth <= 0.0) continue;
    force += params_.stiffness * depth * set[i].normal;
    output->active[output->active_count++] = i;
  }
  // semi-implicit Euler on m dv/dt = F - c v (stable for any period)
  const double m = params_.mass;
  const double c = params_.damping;
  v_repulsion_ = (m * v_repulsion_ + period_ * force) / (m + period_ * c);
  output->v_filtered = input.v_user + v_repulsion_;
  if (output->active_count == 0 && v_repulsion_.norm() < 1e-9) {
    output->status = FilterStatus::kFree;
  } else {
    output->status = output->v_filtered.norm() < 1e-12 ? FilterStatus::kBlocked
                                                       : FilterStatus::kSliding;
  }
  return output->status;
}

}  // namespace glissade
