// The bundled default robot (data/urdf/donbot.urdf): a Donbot-like mobile manipulator.
#pragma once
#include <string>

#include "pivotplan/model/robot_model.hpp"

namespace pivotplan {

/// Root frame, tip frame and options of the bundled robot.
struct DefaultRobot {
  static constexpr const char* kRoot = "map";
  static constexpr const char* kTip = "tool_frame";
  static constexpr const char* kArmBase = "ur_base_link";
  static constexpr const char* kFlange = "tool0";
  /// Finger joints frozen at half the opening, max opening 0.11 m, pivot axis x of tool_frame.
  static ModelOptions options();
  /// Load it from `urdf_path` (data/urdf/donbot.urdf of the package).
  static RobotModel load(const std::string& urdf_path);
};

}  // namespace pivotplan
