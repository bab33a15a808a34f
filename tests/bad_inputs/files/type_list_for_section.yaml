name: types
world: [1, 2, 3]
