version: 1
name: desk_0.72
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
- name: desk_top
  shape:
    type: box
    size:
    - 0.6
    - 1.2
    - 0.03
  pose:
    xyz:
    - 2.3
    - 0.0
    - 0.705
    rpy:
    - 0.0
    - 0.0
    - 0.0
- name: desk_body
  shape:
    type: box
    size:
    - 0.5
    - 1.0999999999999999
    - 0.69
  pose:
    xyz:
    - 2.3499999999999996
    - 0.0
    - 0.345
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
  desk:
    xy:
    - 2.2
    - 0.0
    surface: desk_top
    forward:
    - 1.0
    - 0.0
    - 0.0
assignments:
  E:
  - floor_3
  - desk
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
