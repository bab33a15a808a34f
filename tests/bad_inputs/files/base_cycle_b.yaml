base: base_cycle_a.yaml
name: b
