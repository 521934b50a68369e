include(${CMAKE_CURRENT_SOURCE_DIR}/tests/planner/qp/tests.cmake)
