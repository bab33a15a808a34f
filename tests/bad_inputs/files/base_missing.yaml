base: no_such_base.yaml
name: a
