# Sources of the collision area (paths relative to cpp/).
