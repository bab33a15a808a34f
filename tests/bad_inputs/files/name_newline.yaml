name: "line\nbreak"
