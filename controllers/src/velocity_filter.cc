#include "glissade/controllers/velocity_filter.h"

#include <cmath>
#include <cstring>

namespace glissade {

const char* toString(FilterMode mode) {
  switch (mode) {
    case FilterMode::kOff: return "off";
    case FilterMode::kStop: return "stop";
    case FilterMode::kVsd: return "vsd";
    case FilterMode::kTrTr: return "tr-tr";
    case FilterMode::kTtRr: return "tt-rr";
    case FilterMode::kQp: return "qp";
  }
  return "unknown";
}

bool parseFilterMode(const char* name, FilterMode* mode) {
  for (FilterMode m : {FilterMode::kOff, FilterMode::kStop, FilterMode::kVsd, FilterMode::kTrTr,
                       FilterMode::kTtRr, FilterMode::kQp}) {
    if (std::strcmp(name, toString(m)) == 0) {
      *mode = m;
      return true;
    }
  }
  return false;
}

VelocityFilter::VelocityFilter(const VelocityFilterConfig& config)
    : config_(config),
      tr_tr_(config.task_dim, SlidingVariant::kTrTr, config.sliding),
      tt_rr_(config.task_dim, SlidingVariant::kTtRr, config.sliding),
      stop_(config.sliding.tolerance),
      vsd_(config.task_dim, config.period, config.vsd),
      qp_(config.task_dim, config.sliding.stuck_ratio, config.sliding.tolerance) {}

void VelocityFilter::setMode(FilterMode mode) {
  if (mode != mode_) vsd_.reset();
  mode_ = mode;
}

void VelocityFilter::reset() { vsd_.reset(); }

bool VelocityFilter::commandIsValid(const VectorT& v) const {
  if (v.size() != config_.task_dim || !v.allFinite()) return false;
  if (v.head<3>().norm() > config_.max_linear_speed) return false;
  if (config_.task_dim == 6 && v.tail<3>().norm() > config_.max_angular_speed) return false;
  return true;
}

FilterStatus VelocityFilter::update(const FilterInput& input, FilterOutput* output) {
  if (!commandIsValid(input.v_user)) {
    // caught at the edge: hold still, never pass it on
    ++invalid_commands_;
    output->v_filtered = VectorT::Zero(config_.task_dim);
    output->active_count = 0;
    output->iterations = 0;
    output->status = FilterStatus::kInvalidCommand;
    return output->status;
  }
  switch (mode_) {
    case FilterMode::kOff:
      output->v_filtered = input.v_user;
      output->active_count = 0;
      output->iterations = 0;
      output->status = FilterStatus::kFree;
      return output->status;
    case FilterMode::kStop: return stop_.update(input, output);
    case FilterMode::kVsd: return vsd_.update(input, output);
    case FilterMode::kTrTr: return tr_tr_.update(input, output);
    case FilterMode::kTtRr: return tt_rr_.update(input, output);
    case FilterMode::kQp: return qp_.update(input, output);
  }
  return output->status;
}

}  // namespace glissade
