// The step-size control of the Park integrator (park_integrator.h): a failed step is tried
// again with h / 2; after a run of easy steps (3 in a row, each converged in at most
// easy_iterations Newton iterations) h doubles, up to the largest step. Every change of h
// voids the integrator's history (the method's formulas assume equal steps), which the
// caller restarts.
#pragma once

#include <algorithm>

namespace tdsim::multibody {

class StepSizeControl {
 public:
  StepSizeControl(double initial_step, double max_step, int easy_iterations)
      : h_(initial_step), max_step_(max_step), easy_iterations_(easy_iterations) {}

  double step() const { return h_; }

  // After a failed step: h halved, the run of easy steps broken.
  void rejected() {
    h_ *= 0.5;
    easy_ = 0;
  }

  // After an accepted step of that many Newton iterations: true if h doubled.
  bool accepted(int iterations) {
    if (iterations > easy_iterations_) {
      easy_ = 0;
      return false;
    }
    if (++easy_ < 3 || h_ >= max_step_) return false;
    h_ = std::min(2.0 * h_, max_step_);
    easy_ = 0;
    return true;
  }

 private:
  double h_;
  double max_step_;
  int easy_iterations_;
  int easy_ = 0;  // easy steps in a row
};

}  // namespace tdsim::multibody
