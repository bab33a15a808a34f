name: numbers
channel:
  p_max: 1e999
