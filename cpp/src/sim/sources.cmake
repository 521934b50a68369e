# Sources of the sim area (paths relative to cpp/).
