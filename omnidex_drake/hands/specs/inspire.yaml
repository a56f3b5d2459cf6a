# Inspire RH56DFTP right hand. Model: models/hands/inspire/inspire_right.urdf (kinematics of
# dex-urdf [S5]); conventions from the RH56DFTP user manual [S1]; source tags [S#] refer to
# shared/reference/models_and_hardware.md.
name: inspire
description: >-
  Inspire RH56DFTP right hand: 12 joints, 6 linear-servo actuators, 6 force sensors; kinematics
  of dex-urdf inspire_hand_right.urdf [S5], register conventions of the FTP manual [S1].
handedness: right
model: package://omnidex/hands/inspire/inspire_right.urdf
base_link: base
# Fingers curl toward +x of `base` (fingertips at the upper limits move from x ~ 1 mm to
# x ~ 37 mm, reference section 1.3(a)).
palm_normal_H: [1.0, 0.0, 0.0]
# The hand's wrist flange sits on the 12 mm adapter plate; palm toward +x of E.
# Centre of a power grasp of a 65 mm cylinder: on the palm normal in front of the palm at the
# proximal phalanges, 5 mm clear of the power_preshape hand (signed-distance search).
grasp_center_H: [0.054, 0.0, 0.13]
# Robot / human middle-finger length, MCP to tip: 77 mm (32 + 45, dex-urdf [S5]) / 92 mm (human/skeleton.py middle finger).
finger_scale: 0.84
# The robot hand imitating the human one: H's +z along M's +x (toward the fingers), H's +x
# (palm normal) along M's +z, so H's +y (thumb side) is M's -y; H sits 47 mm behind the human
# wrist so that the robot's MCP axes (137 mm from H) meet the human knuckles (~90 mm from the
# wrist, human/skeleton.py), and 11 mm dorsal so that the palm's front face (23 mm in front of
# H) lies where a human palm surface does, ~12 mm palmar of the knuckle line (assumed).
X_MH:
  translation: [-0.047, 0.0, -0.011]
  rotation: !Rpy {deg: [0.0, -90.0, 180.0]}
X_EH:
  translation: [0.0, 0.0, 0.012]
# Gains: the real actuators are non-backdrivable linear servos that push to FORCE_SET when a
# finger is blocked, so the implicit PD is stiff: 2 N.m/rad is ~8 N at a 5 cm fingertip lever
# per 0.2 rad (about 1 cm at the tip) of error, so a finger blocked at the grasp reaches its
# force target before its squeeze set-point 1 cm further in. (0.5 N.m/rad reached only ~2 N
# there; 5 and more made the open-loop demo closing knock the can out of the index's reach.)
# The force ceiling of a finger defaults to 10 N (the FTP grips with 30 N over five fingers
# [S1 1.1]; FORCE_SET reaches 3000 g = 29 N [S1 2.6.12]).
# position_encoding: ANGLE_SET/ANGLE_ACT 0..1000, 1000 = open = the joint's lower limit,
# 0 = closed = its upper limit [S1 2.6.11]; the linear map over the joint range is the
# integrators' convention [S3, S4] (reference section 10.2).
# device_index: register order little, ring, middle, index, thumb bend, thumb rotation [S1].
actuators:
  - name: thumb_proximal_yaw
    joint: thumb_proximal_yaw_joint
    finger: thumb
    kp: 2.0
    kd: 0.02
    default_force_limit: 10.0
    position_encoding: {model_a: 0.0, model_b: 1.308, raw_a: 1000, raw_b: 0, raw_min: 0, raw_max: 1000}
    device_index: 5
  - name: thumb_proximal_pitch
    joint: thumb_proximal_pitch_joint
    finger: thumb
    human_flexion: thumb_mcp
    kp: 2.0
    kd: 0.02
    default_force_limit: 10.0
    position_encoding: {model_a: 0.0, model_b: 0.6, raw_a: 1000, raw_b: 0, raw_min: 0, raw_max: 1000}
    device_index: 4
  - name: index_proximal
    joint: index_proximal_joint
    finger: index
    human_flexion: index_mcp
    kp: 2.0
    kd: 0.02
    default_force_limit: 10.0
    position_encoding: {model_a: 0.0, model_b: 1.47, raw_a: 1000, raw_b: 0, raw_min: 0, raw_max: 1000}
    device_index: 3
  - name: middle_proximal
    joint: middle_proximal_joint
    finger: middle
    human_flexion: middle_mcp
    kp: 2.0
    kd: 0.02
    default_force_limit: 10.0
    position_encoding: {model_a: 0.0, model_b: 1.47, raw_a: 1000, raw_b: 0, raw_min: 0, raw_max: 1000}
    device_index: 2
  - name: ring_proximal
    joint: ring_proximal_joint
    finger: ring
    human_flexion: ring_mcp
    kp: 2.0
    kd: 0.02
    default_force_limit: 10.0
    position_encoding: {model_a: 0.0, model_b: 1.47, raw_a: 1000, raw_b: 0, raw_min: 0, raw_max: 1000}
    device_index: 1
  - name: pinky_proximal
    joint: pinky_proximal_joint
    finger: pinky
    human_flexion: pinky_mcp
    kp: 2.0
    kd: 0.02
    default_force_limit: 10.0
    position_encoding: {model_a: 0.0, model_b: 1.47, raw_a: 1000, raw_b: 0, raw_min: 0, raw_max: 1000}
    device_index: 0
# The URDF's <mimic> tags [S5]; a test checks that the two agree.
couplers:
  - {follower: thumb_intermediate_joint, leader: thumb_proximal_pitch_joint, ratio: 1.334, offset: 0.0}
  - {follower: thumb_distal_joint, leader: thumb_proximal_pitch_joint, ratio: 0.667, offset: 0.0}
  - {follower: index_intermediate_joint, leader: index_proximal_joint, ratio: 1.06399, offset: -0.04545}
  - {follower: middle_intermediate_joint, leader: middle_proximal_joint, ratio: 1.06399, offset: -0.04545}
  - {follower: ring_intermediate_joint, leader: ring_proximal_joint, ratio: 1.06399, offset: -0.04545}
  - {follower: pinky_intermediate_joint, leader: pinky_proximal_joint, ratio: 1.06399, offset: -0.04545}
# Human keypoints (MediaPipe order): tips 4/8/12/16/20; thumb IP 3 = the distal joint,
# finger PIP 6/10/14/18 = the intermediate joint (each link frame sits on its joint axis).
fingers:
  - name: thumb
    tip_frame: thumb_tip
    pad_frame: thumb_pad_center
    tip_normal: [-0.5696, 0.8219, 0.0]
    force_links: [thumb_proximal, thumb_intermediate, thumb_distal]
    correspondences:
      - {keypoint: 4, frame: thumb_tip, weight: 1.0}
      - {keypoint: 3, frame: thumb_distal, weight: 0.3}
      - {keypoint: 2, frame: thumb_intermediate, weight: 0.1}
  - name: index
    tip_frame: index_tip
    pad_frame: index_pad_center
    tip_normal: [-1.0, 0.0, 0.0]
    force_links: [index_proximal, index_intermediate]
    correspondences:
      - {keypoint: 8, frame: index_tip, weight: 1.0}
      - {keypoint: 6, frame: index_intermediate, weight: 0.3}
  - name: middle
    tip_frame: middle_tip
    pad_frame: middle_pad_center
    tip_normal: [-1.0, 0.0, 0.0]
    force_links: [middle_proximal, middle_intermediate]
    correspondences:
      - {keypoint: 12, frame: middle_tip, weight: 1.0}
      - {keypoint: 10, frame: middle_intermediate, weight: 0.3}
  - name: ring
    tip_frame: ring_tip
    pad_frame: ring_pad_center
    tip_normal: [-1.0, 0.0, 0.0]
    force_links: [ring_proximal, ring_intermediate]
    correspondences:
      - {keypoint: 16, frame: ring_tip, weight: 1.0}
      - {keypoint: 14, frame: ring_intermediate, weight: 0.3}
  - name: pinky
    tip_frame: pinky_tip
    pad_frame: pinky_pad_center
    tip_normal: [-1.0, 0.0, 0.0]
    force_links: [pinky_proximal, pinky_intermediate]
    correspondences:
      - {keypoint: 20, frame: pinky_tip, weight: 1.0}
      - {keypoint: 18, frame: pinky_intermediate, weight: 0.3}
# FORCE_SET 0..3000 g, FORCE_ACT -4000..4000 g [S1 2.6.12, 2.6.16]; 1 g-force = 9.80665e-3 N.
force_encoding:
  raw_per_newton: 101.9716
  set_min: 0
  set_max: 3000
  measured_min: -4000
  measured_max: 4000
# Named configurations (actuator order above). power_preshape: the thumb turned part-way into
# opposition (yaw 0.6 of 1.308 rad; at the full yaw the open thumb sticks out 113 mm along the
# palm normal, through a can in front of the palm), everything else open; the demo closes
# from here.
configurations:
  power_preshape: [0.6, 0.0, 0.0, 0.0, 0.0, 0.0]
