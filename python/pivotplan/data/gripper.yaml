# Gripper, pads and sensors of pivotplan's grasp controller and simulator (SI units).
# Pads: contact radius rho = delta * fn^gamma, pressure (1 - r^k)^(1/k) (Costanzo et al. 2019;
# delta 0.0044-0.0055 m, gamma 0.26-0.30 are the values identified on the sensor pads).
version: 1
pads:
  - {delta: 0.0050, gamma: 0.28, k: 4}
  - {delta: 0.0048, gamma: 0.27, k: 4}
controller:
  safety_gain: 1.1        # gain on the limit-surface minimum [-]
  min_force: 1.0          # floor of the grasp force [N]
  max_force: 80.0         # WSG-50 maximum grasp force [N]
  grasp_force: 5.0        # target force of the grasp ramp [N]
  ramp_rate: 20.0         # grasp / pivot-entry / release ramp [N/s]
  contact_force: 0.3      # measured force that counts as contact [N]
  kp: 5.0                 # dynamic part, proportional [N s/rad]
  ki: 50.0                # dynamic part, pseudo-integral [N/rad]
  leak_time: 1.0          # pseudo-integral leak [s]
  dynamic_max: 20.0       # dynamic part saturation [N]
  omega_deadband: 0.02    # [rad/s]
gripper:
  stiffness: 3000.0       # finger + pad stiffness [N/m]
  max_speed: 0.42         # finger speed limit [m/s]
  force_gain: 0.02        # force loop gain [(m/s)/N]
  lag: 0.02               # speed lag [s]
  delay: 0.004            # command delay [s]
  max_opening: 0.11       # [m]
sensor:
  rate: 500.0             # [Hz]
  force_noise: 0.02       # [N] std
  torque_noise: 0.0002    # [N m] std
  force_bias: 0.0         # [N]
  torque_bias: 0.0        # [N m]
