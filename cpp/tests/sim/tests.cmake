# Tests of the sim area (paths relative to cpp/).
pivotplan_add_test(test_grasp_sim tests/sim/test_grasp_sim.cpp)
pivotplan_add_test(test_gripper_plant tests/sim/test_gripper_plant.cpp)
target_link_libraries(test_gripper_plant PRIVATE util)
pivotplan_add_test(test_tactile_pad_model tests/sim/test_tactile_pad_model.cpp)
