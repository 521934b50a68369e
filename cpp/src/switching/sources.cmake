# Sources of the switching area (paths relative to cpp/).
