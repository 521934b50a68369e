# The modality switch: deriveSwitchEvents against hand-built profiles and a brute-force
# reference; SwitchRuntime fed with planned samples. Overrides global operator new (allocation
# counter), so it is a binary of its own.
pivotplan_add_test(test_switching tests/switching/test_switching.cpp)
