// Tiny timing helpers shared by the C++ benchmarks (they print JSON; never run as tests).
#pragma once
#include <algorithm>
#include <chrono>
#include <vector>

namespace pivotplan::bench {

/// Median over `rounds` of the mean time per call [us] of `reps` calls of f.
template <class F>
double medianMicros(F&& f, int reps = 2000, int rounds = 15) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) f();  // warm up
  for (int r = 0; r < rounds; ++r) {
    const auto a = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) f();
    const auto b = std::chrono::steady_clock::now();
    t.push_back(std::chrono::duration<double, std::micro>(b - a).count() / reps);
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

/// Keeps the optimizer from removing a computation.
template <class T>
inline void doNotOptimize(T const& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

}  // namespace pivotplan::bench
