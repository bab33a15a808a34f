base: [a, b]
name: a
