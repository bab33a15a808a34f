name: a/b
