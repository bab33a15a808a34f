world:
  buildings:
    geojson: buildings_not_geojson.yaml
    origin: [8.5417, 47.3769]
