include(${CMAKE_CURRENT_SOURCE_DIR}/tests/planner/qp/tests.cmake)
pivotplan_add_test(test_planner tests/planner/test_tasks.cpp tests/planner/test_motion_planner.cpp
                   tests/planner/test_qp_builder.cpp tests/planner/test_joint_limits.cpp)
pivotplan_add_test(test_planner_request_checks tests/planner/test_request_checks.cpp)
