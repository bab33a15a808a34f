name: unknown
wrld:
  uavs: 3
