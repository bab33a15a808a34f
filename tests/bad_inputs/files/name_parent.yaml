name: ..
