#include "pivotplan/sim/tactile_sensor_model.hpp"

#include <cmath>
#include <string>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

void validateSensor(const TactileSensorParams& p) {
  auto req = [](bool ok, const char* f, double v) {
    if (!ok)
      throw InputError(std::string("TactileSensorParams.") + f + ": out of range, got " +
                       std::to_string(v));
  };
  // [1, 10000] Hz (pivotplan-rt's rate is at most 10000 Hz too): the simulators count ticks
  // and delay lines in ints of duration * rate; 1e-6 Hz would be one tick a week.
  if (!(p.rate >= kMinSensorRate && p.rate <= kMaxSensorRate))
    throw InputError("TactileSensorParams.rate: must be in [1, 10000] Hz, got " +
                     std::to_string(p.rate));
  req(p.force_noise >= 0 && std::isfinite(p.force_noise), "force_noise", p.force_noise);
  req(p.torque_noise >= 0 && std::isfinite(p.torque_noise), "torque_noise", p.torque_noise);
  req(std::isfinite(p.force_bias), "force_bias", p.force_bias);
  req(std::isfinite(p.torque_bias), "torque_bias", p.torque_bias);
}

TactileSensorModel::TactileSensorModel(const TactileSensorParams& p) : p_(p), rng_(p.seed) {
  validateSensor(p);
}

Wrench TactileSensorModel::measure(const Wrench& truth) {
  Wrench w = truth;
  for (int i = 0; i < 3; ++i) w[i] += p_.force_noise * n_(rng_);
  for (int i = 3; i < 6; ++i) w[i] += p_.torque_noise * n_(rng_);
  w[1] += p_.force_bias;
  w[2] += p_.force_bias;
  w[3] += p_.torque_bias;
  return w;
}

}  // namespace pivotplan
