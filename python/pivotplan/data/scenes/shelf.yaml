version: 1
name: shelf
objects:
- name: floor
  shape:
    type: box
    size:
    - 12.0
    - 12.0
    - 0.02
  pose:
    xyz:
    - 0.0
    - 0.0
    - -0.01
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: shelf_back
  shape:
    type: box
    size:
    - 0.02
    - 1.0
    - 1.75
  pose:
    xyz:
    - 2.49
    - 0.0
    - 0.875
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: shelf_left
  shape:
    type: box
    size:
    - 0.5
    - 0.02
    - 1.75
  pose:
    xyz:
    - 2.25
    - 0.49
    - 0.875
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: shelf_right
  shape:
    type: box
    size:
    - 0.5
    - 0.02
    - 1.75
  pose:
    xyz:
    - 2.25
    - -0.49
    - 0.875
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: shelf_top
  shape:
    type: box
    size:
    - 0.5
    - 1.0
    - 0.02
  pose:
    xyz:
    - 2.25
    - 0.0
    - 1.74
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: layer_0.20
  shape:
    type: box
    size:
    - 0.5
    - 0.96
    - 0.02
  pose:
    xyz:
    - 2.25
    - 0.0
    - 0.19
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: layer_0.60
  shape:
    type: box
    size:
    - 0.5
    - 0.96
    - 0.02
  pose:
    xyz:
    - 2.25
    - 0.0
    - 0.59
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: layer_0.93
  shape:
    type: box
    size:
    - 0.5
    - 0.96
    - 0.02
  pose:
    xyz:
    - 2.25
    - 0.0
    - 0.92
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: layer_1.31
  shape:
    type: box
    size:
    - 0.5
    - 0.96
    - 0.02
  pose:
    xyz:
    - 2.25
    - 0.0
    - 1.3
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: shelf_plinth
  shape:
    type: box
    size:
    - 0.5
    - 0.96
    - 0.18000000000000002
  pose:
    xyz:
    - 2.25
    - 0.0
    - 0.09000000000000001
    rpy:
    - 0.0
    - 0.0
    - 0.0
pick_spots:
  floor_1:
    xy:
    - 0.75
    - 0.7
    surface: floor
    forward:
    - 1.0
    - 0.0
    - 0.0
  floor_2:
    xy:
    - 0.75
    - -0.7
    surface: floor
    forward:
    - 1.0
    - 0.0
    - 0.0
  floor_3:
    xy:
    - 1.05
    - 0.7
    surface: floor
    forward:
    - 1.0
    - 0.0
    - 0.0
  floor_4:
    xy:
    - 1.05
    - -0.7
    surface: floor
    forward:
    - 1.0
    - 0.0
    - 0.0
place_spots:
  layer_0.20:
    xy:
    - 2.2
    - 0.0
    surface: layer_0.20
    forward:
    - 1.0
    - 0.0
    - 0.0
  layer_0.60:
    xy:
    - 2.2
    - 0.0
    surface: layer_0.60
    forward:
    - 1.0
    - 0.0
    - 0.0
  layer_0.93:
    xy:
    - 2.2
    - 0.0
    surface: layer_0.93
    forward:
    - 1.0
    - 0.0
    - 0.0
  layer_1.31:
    xy:
    - 2.2
    - 0.0
    surface: layer_1.31
    forward:
    - 1.0
    - 0.0
    - 0.0
assignments:
  A:
  - floor_1
  - layer_0.20
  B:
  - floor_2
  - layer_0.60
  C:
  - floor_3
  - layer_0.93
  D:
  - floor_4
  - layer_1.31
robot_start:
  base:
  - 0.0
  - 0.0
  - 0.0
  arm:
  - 0.0
  - -1.9
  - 1.9
  - -1.5707963267948966
  - -1.5707963267948966
  - 0.0
