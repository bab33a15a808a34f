# Approach 'dynamic' (SPEC §6): the proposed dynamic collaboration approach.
# paper.yaml (the paper's scenario) but for the name and the lines that name
# its algorithms: `swarmtrack config scenarios/dynamic.yaml` prints every field.
base: paper.yaml
name: dynamic
association:
  clusterer: ceta
planning:
  planner: jssct
power:
  policy: jamfg
engine:
  adapt_gains: true
