pivotplan_add_bench(bench_kinematics bench/model/bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE pivotplan::orocos-kdl pivotplan::kdl_parser
                      pivotplan::urdfdom_model)
