# Approach 'fpc' (SPEC §6): SCT-APF + fractional power control [05].
# paper.yaml (the paper's scenario) but for the name and the lines that name
# its algorithms: `swarmtrack config scenarios/fpc.yaml` prints every field.
base: paper.yaml
name: fpc
association:
  clusterer: ceta
planning:
  planner: sct
power:
  policy: fractional
engine:
  adapt_gains: false
