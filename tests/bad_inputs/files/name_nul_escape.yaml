name: "a\0b"
