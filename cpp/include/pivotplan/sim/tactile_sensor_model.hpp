// The tactile sensors: a finger wrench (contact_model.hpp convention) plus Gaussian noise and a
// constant bias, sampled at the sensor rate.
#pragma once
#include <random>

#include "pivotplan/control/contact_model.hpp"

namespace pivotplan {

/// Bounds of TactileSensorParams::rate [Hz].
inline constexpr double kMinSensorRate = 1.0, kMaxSensorRate = 10000.0;

/// Sensor parameters.
struct TactileSensorParams {
  double rate = 500.0;         ///< sample rate [Hz], in [kMinSensorRate, kMaxSensorRate]
  double force_noise = 0.02;   ///< standard deviation of each force component [N], >= 0
  double torque_noise = 2e-4;  ///< standard deviation of each moment component [N m], >= 0
  double force_bias = 0.0;     ///< bias of the tangential force components [N]
  double torque_bias = 0.0;    ///< bias of the torsional moment [N m]
  unsigned seed = 1;           ///< noise seed
};

/// Throws InputError naming the field.
void validateSensor(const TactileSensorParams& p);

/// Noisy reading of a true wrench.
class TactileSensorModel {
 public:
  explicit TactileSensorModel(const TactileSensorParams& p);
  Wrench measure(const Wrench& truth);
  const TactileSensorParams& params() const noexcept { return p_; }

 private:
  TactileSensorParams p_;
  std::mt19937 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

}  // namespace pivotplan
