# The paper's scenario over a town (issue 18): 36 buildings of mixed shapes
# from scenarios/data/town.geojson (L-shapes, rotated blocks, courtyards,
# hexagons, a round tower, houses, a raised part, and a street canyon 8 m wide,
# narrower than 2 d0 = 10 m), plus a round silo as a cylinder. The targets and
# jammers fly over the town at 70 m (every roof is lower); the UAVs launch at
# 40 m and must get round or over the buildings to reach them. Every field
# not listed is the paper's (base: paper.yaml).
base: paper.yaml
name: town
world:
  target:
    altitude: 70        # above every roof (the highest is 58 m)
  obstacles:            # replaces the paper's four boxes
    - {kind: cylinder, centre: [-150, -220], radius: 7, base: 0, top: 40}   # a silo
  buildings:
    geojson: data/town.geojson   # relative to this file
    origin: [8.5417, 47.3769]    # lon, lat of the local east-north origin
    default_height: 10           # houses without height or building:levels
