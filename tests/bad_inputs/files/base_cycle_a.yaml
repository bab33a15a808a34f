base: base_cycle_b.yaml
name: a
