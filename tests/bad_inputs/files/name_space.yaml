name: "two words"
