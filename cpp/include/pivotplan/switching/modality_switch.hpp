// The control-modality switch (the paper's section III-C): from the planned pivot-joint
// velocity, the times at which the grasp controller switches between slipping avoidance (SA:
// the object held firmly) and gripper pivoting (GP: the object free to turn between the
// fingers). Depends on Eigen and the standard library only (usable on the real-time side).
#pragma once
#include <vector>

namespace pivotplan {

enum class Modality { SlippingAvoidance = 0, GripperPivoting = 1 };
const char* to_string(Modality mode);

/// Switch to `mode` at time t [s]; `sample` is the index of the trajectory sample it starts at.
struct SwitchEvent {
  double t = 0.0;
  Modality mode = Modality::SlippingAvoidance;
  int sample = 0;
};

struct ModalitySwitchOptions {
  double threshold = 0.01;    ///< |pivot velocity| above this [rad/s] means pivoting.
  double min_duration = 0.0;  ///< Segments shorter than this [s] merge into their neighbour.
};

/// Events from samples t [s] (increasing), the pivot joint's velocity [rad/s] and whether the
/// object is held at each sample. The first held sample starts a segment; every change of mode
/// while held is an event. Samples not held produce no events. Throws InputError on sizes that
/// differ, a non-finite value, decreasing times or bad options.
std::vector<SwitchEvent> deriveSwitchEvents(const std::vector<double>& t,
                                            const std::vector<double>& pivot_velocity,
                                            const std::vector<char>& holding,
                                            const ModalitySwitchOptions& options = {});

}  // namespace pivotplan
