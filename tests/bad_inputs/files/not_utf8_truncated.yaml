name: trunc
# â‚
