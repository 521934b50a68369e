// Firing the modality switch at run time: fed with (time, measured joint positions) samples,
// it tracks how far the executed motion has progressed along the planned one and emits each
// switch event when the execution reaches the planned sample where it starts. "Reaches" is
// "is nearer to it than to the sample before": an event fires up to half a plan step early
// (25 ms at the default dt of 0.05 s), ahead of the plan rather than behind it. Real-time safe:
// everything is allocated at construction; update() never allocates and never throws.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "pivotplan/switching/modality_switch.hpp"

namespace pivotplan {

enum class SwitchRuntimeStatus {
  Ok = 0,    ///< Progress tracked; maybe an event fired.
  Finished,  ///< Past the last event.
  BadInput,  ///< Wrong size or non-finite q or t; nothing changed.
  Diverged,  ///< The measured q is far (> divergence_tolerance) from the plan.
};

struct SwitchRuntimeOptions {
  int window = 20;  ///< Samples searched ahead of the current progress.
  double divergence_tolerance =
      0.2;  ///< Weighted distance to the plan that counts as lost [rad or m].
};

struct SwitchRuntimeOutput {
  SwitchRuntimeStatus status = SwitchRuntimeStatus::Ok;
  bool fired = false;       ///< An event fired in this update.
  GraspCommandEvent event;  ///< The event that fired (valid if fired).
  int progress = 0;         ///< Index of the planned sample matched.
  double distance = 0.0;    ///< Distance of q to that sample [rad or m].
};

class SwitchRuntime {
 public:
  /// planned_q: samples x joints of the robot joints the controller hears (no pivot joint);
  /// events from deriveSwitchEvents on the same samples. Throws InputError on bad sizes.
  SwitchRuntime(Eigen::MatrixXd planned_q, std::vector<GraspCommandEvent> events,
                const SwitchRuntimeOptions& options = {});
  /// One measurement: t [s] and q (planned_q.cols() entries). Emits at most one event per call
  /// (the earliest not yet fired that the progress has reached); when the progress passes
  /// several at once, the others fire on the following calls, one per call, in order (at the
  /// 500 Hz control rate, 2 ms apart).
  SwitchRuntimeOutput update(double t, const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Back to the start of the plan.
  void reset();
  int nextEvent() const { return next_; }
  const std::vector<GraspCommandEvent>& events() const { return events_; }

 private:
  Eigen::MatrixXd planned_;
  std::vector<GraspCommandEvent> events_;
  SwitchRuntimeOptions options_;
  int progress_ = 0;
  int next_ = 0;
};

}  // namespace pivotplan
