# Approach 'coop06' (SPEC §6): cooperative control of [06]: SCT-APF + MFG without jammer.
# Same as paper.yaml except the name and the lines that name algorithms.
# The paper's scenario (SPEC §1 defaults, Table II values). Every field not
# listed takes its default: `swarmtrack config scenarios/paper.yaml` prints all.
name: coop06
seed: 1
world:
  uavs: 100           # N
  targets: 5          # M targets, M jammers
  step_length: 0.5    # L, m per step (5 m/s at dt = 0.1 s)
  v_max: 20           # m/s
  d_max: 10           # completion radius, m
  deployment:
    kind: clustered   # 5 groups of 20 UAVs; calibrated to the paper's Table III k-means row
    groups: 5
    launch_square: 121.1
    launch_center: [0, 0, 40]
    sigma: 5.72
  target:
    ring_radius: 350
    altitude: 30
    speed: 3          # v_tar, m/s
    heading: random
  jammer:
    offset_left: 6    # m, left of the target's heading
    offset_up: 3      # m
  obstacles:          # 20 x 20 x 60 m buildings, centres at radius 130 m
    - {min: [95.172, 66.412, 0], max: [115.172, 86.412, 60]}      # 36 deg
    - {min: [-86.412, 95.172, 0], max: [-66.412, 115.172, 60]}    # 126 deg
    - {min: [-115.172, -86.412, 0], max: [-95.172, -66.412, 60]}  # 216 deg
    - {min: [66.412, -115.172, 0], max: [86.412, -95.172, 60]}    # 306 deg
time:
  slot_duration: 10   # T, s
  subslots: 100       # Y
  slots: 15           # Lambda
  max_steps: 6000
channel:
  path_loss_exponent: 4
  d_ref: 1
  fading: nakagami
  nakagami_m: 2
  noise_power: 1.0e-8
  sinr_threshold_db: 3
  p_max: 0.1
  jammer_power: 0.4
  plan: shared
association:
  clusterer: ceta
planning:
  planner: sct
power:
  policy: mfg_nojam
engine:
  adapt_gains: false
