# A small swarm through the interference tree (channel.interference: tree),
# 10 steps per slot: the 1-vs-2-thread and memory-limit tests.
name: tree-small
seed: 1
world:
  uavs: 2000
  scale:
    per_group: 20
time:
  subslots: 10
  max_steps: 20
channel:
  interference: tree
engine:
  trajectory_decimation: 5
  trajectory_uav_stride: 7
