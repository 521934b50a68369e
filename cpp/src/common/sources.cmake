# Sources of the common area (real-time safe helpers go into pivotplan_rt).
list(APPEND PIVOTPLAN_RT_SOURCES src/common/version.cpp)
