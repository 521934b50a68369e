# Sources of the control area: real-time safe, so they go into pivotplan_rt (Eigen only).
