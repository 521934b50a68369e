# Sources of the planner area (paths relative to cpp/).
include(${CMAKE_CURRENT_SOURCE_DIR}/src/planner/qp/sources.cmake)
