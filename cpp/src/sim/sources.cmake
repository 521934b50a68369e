# Sources of the sim area (paths relative to cpp/).
list(APPEND PIVOTPLAN_SOURCES
  src/sim/tool_motion.cpp
  src/sim/gripper_model.cpp
  src/sim/tactile_sensor_model.cpp
  src/sim/grasp_sim.cpp)
