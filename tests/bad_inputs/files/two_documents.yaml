name: one
---
name: two
