# Sources of the model area (paths relative to cpp/).
list(APPEND PIVOTPLAN_SOURCES
  src/model/shape.cpp
  src/model/robot_model.cpp
  src/model/kinematics.cpp
  src/model/default_robot.cpp)
