name: cross
world:
  step_length: 5
  v_max: 20
