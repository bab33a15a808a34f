# Approach 'uniform' (SPEC §6): SCT-APF + uniform transmit power.
# paper.yaml (the paper's scenario) but for the name and the lines that name
# its algorithms: `swarmtrack config scenarios/uniform.yaml` prints every field.
base: paper.yaml
name: uniform
association:
  clusterer: ceta
planning:
  planner: sct
power:
  policy: uniform
engine:
  adapt_gains: false
