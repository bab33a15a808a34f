name: types
engine:
  adapt_gains: maybe
