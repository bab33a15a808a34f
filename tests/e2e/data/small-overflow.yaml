# A run that fails, for the sweep tests: small.yaml with a step length so
# large (1e150 m per step; v_max raised with it, so the file is valid) that
# the UAV positions overflow and the run's metrics are no longer finite.
base: small.yaml
name: small-overflow
world:
  step_length: 1.0e+150
  v_max: 1.0e+152
