// The virtual spring-damper baseline (thesis 1.6.5, [11], [15]): reactive repulsion.
#pragma once

#include "glissade/controllers/filter_input.h"
#include "glissade/controllers/filter_status.h"

namespace glissade {

// Virtual mass, stiffness and damping of the repulsion.
struct VsdParameters {
  double mass = 2.0;         // virtual inertia of the end effector [kg]
  double stiffness = 400.0;  // spring constant per metre (or radian) inside the activation zone [N/m]
  double damping = 40.0;     // damping of the repulsion velocity [N s/m]
};

// Every limitation closer than its activation distance pushes with a spring force
// k * (activation_distance - distance) along its normal (applied at the limitation point and
// carried to the end effector by its normal); the repulsion velocity v_r integrates
//   mass * dv_r/dt = sum_i normal_i k depth_i - damping * v_r,
// and the output is v_user + v_r. It is stateful: reset() when the scene restarts.
class VsdFilter {
 public:
  VsdFilter(int task_dim, double period, VsdParameters params = {});

  FilterStatus update(const FilterInput& input, FilterOutput* output);
  void reset();

  const VsdParameters& parameters() const { return params_; }
  void setParameters(const VsdParameters& params) { params_ = params; }

 private:
  int task_dim_;
  double period_;  // control period [s]
  VsdParameters params_;
  VectorT v_repulsion_;
};

}  // namespace glissade
