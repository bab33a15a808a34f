name: numbers
channel:
  p_max: .inf
