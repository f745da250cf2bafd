#include "gui/panel_history.h"

#include <algorithm>

namespace glissade {

PanelHistory::PanelHistory(int dof, int capacity, double interval)
    : capacity_(std::max(capacity, 2)), interval_(interval), joints_(dof) {}

void PanelHistory::push(std::vector<float>* series, float value) {
  // oldest first: drop the front once full (small buffers, at the panel's rate)
  if (static_cast<int>(series->size()) >= capacity_) series->erase(series->begin());
  series->push_back(value);
}

void PanelHistory::add(const PanelSnapshot& snapshot) {
  if (snapshot.t < last_t_ + interval_ - 1e-12 && snapshot.t >= last_t_) return;
  last_t_ = snapshot.t;
  for (int i = 0; i < dof() && i < snapshot.q.size(); ++i) {
    push(&joints_[i], static_cast<float>(snapshot.q[i]));
  }
  push(&clearance_, static_cast<float>(std::min(snapshot.min_clearance, 0.25)));
}

void PanelHistory::clear() {
  last_t_ = -1e18;
  for (auto& j : joints_) j.clear();
  clearance_.clear();
}

}  // namespace glissade
