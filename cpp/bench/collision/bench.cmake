# Benchmarks of the collision area.
pivotplan_add_bench(bench_collision bench/collision/bench_collision.cpp)
