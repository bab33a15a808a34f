name: syntax
world: *nowhere
