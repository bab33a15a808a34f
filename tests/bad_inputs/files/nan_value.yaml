name: numbers
channel:
  p_max: .nan
