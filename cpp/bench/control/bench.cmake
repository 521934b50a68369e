# Benchmarks of the control area (paths relative to cpp/).
pivotplan_add_bench(bench_control bench/control/bench_control.cpp)
