name: syntax
world: "unterminated
