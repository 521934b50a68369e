# Benchmarks of the planner area (paths relative to cpp/).
pivotplan_add_bench(bench_qp bench/planner/bench_qp.cpp)
target_include_directories(bench_qp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests/planner/qp)
