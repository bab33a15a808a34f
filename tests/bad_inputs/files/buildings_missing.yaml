world:
  buildings:
    geojson: no_such_town.geojson
    origin: [8.5417, 47.3769]
