# Approach 'coop06' (SPEC §6): cooperative control of [06]: SCT-APF + MFG without jammer.
# paper.yaml (the paper's scenario) but for the name and the lines that name
# its algorithms: `swarmtrack config scenarios/coop06.yaml` prints every field.
base: paper.yaml
name: coop06
association:
  clusterer: ceta
planning:
  planner: sct
power:
  policy: mfg_nojam
engine:
  adapt_gains: false
