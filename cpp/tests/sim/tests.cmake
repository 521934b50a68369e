# Tests of the sim area (paths relative to cpp/).
pivotplan_add_test(test_grasp_sim tests/sim/test_grasp_sim.cpp)
