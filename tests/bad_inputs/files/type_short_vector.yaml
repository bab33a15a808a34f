name: types
world:
  deployment:
    launch_center: [0, 0]
