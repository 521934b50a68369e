# Sources of the planner area (paths relative to cpp/).
list(APPEND PIVOTPLAN_SOURCES
  src/planner/tasks.cpp
  src/planner/limits.cpp
  src/planner/qp_builder.cpp
  src/planner/trajectory.cpp
  src/planner/environment.cpp
  src/planner/motion_planner.cpp
  src/planner/pick_and_place.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/src/planner/qp/sources.cmake)
