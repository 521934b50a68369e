# Sources of the planner area (paths relative to cpp/).
