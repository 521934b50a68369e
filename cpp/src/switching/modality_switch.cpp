#include "pivotplan/switching/modality_switch.hpp"

#include <cmath>
#include <string>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

const char* to_string(Modality mode) {
  return mode == Modality::GripperPivoting ? "gripper_pivoting" : "slipping_avoidance";
}

std::vector<SwitchEvent> deriveSwitchEvents(const std::vector<double>& t,
                                            const std::vector<double>& v,
                                            const std::vector<char>& holding,
                                            const ModalitySwitchOptions& options) {
  if (t.size() != v.size() || t.size() != holding.size())
    throw InputError("modality switch: t, pivot velocity and holding differ in length");
  if (!(options.threshold >= 0) || !std::isfinite(options.threshold))
    throw InputError("modality switch: threshold must be >= 0 and finite");
  if (!(options.min_duration >= 0) || !std::isfinite(options.min_duration))
    throw InputError("modality switch: min_duration must be >= 0 and finite");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(v[i]))
      throw InputError("modality switch: sample " + std::to_string(i) + " is not finite");
    if (i > 0 && t[i] < t[i - 1])
      throw InputError("modality switch: times decrease at sample " + std::to_string(i));
  }
  // Raw segments: a new event wherever the mode changes while held.
  std::vector<SwitchEvent> raw;
  bool was_held = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!holding[i]) {
      was_held = false;
      continue;
    }
    const Modality mode = std::abs(v[i]) > options.threshold ? Modality::GripperPivoting
                                                              : Modality::SlippingAvoidance;
    if (!was_held || raw.empty() || raw.back().mode != mode)
      raw.push_back({t[i], mode, static_cast<int>(i)});
    was_held = true;
  }
  if (options.min_duration <= 0.0 || raw.size() < 2) return raw;
  // Debounce: a segment shorter than min_duration takes the mode of the one before it.
  std::vector<SwitchEvent> out;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const double end = k + 1 < raw.size() ? raw[k + 1].t : t.back();
    const bool short_segment = end - raw[k].t < options.min_duration && k > 0;
    if (short_segment) continue;
    if (!out.empty() && out.back().mode == raw[k].mode) continue;
    out.push_back(raw[k]);
  }
  return out;
}

}  // namespace pivotplan
