# Defaults sweep (2026-12-19-defaults-sweep.md): one of 15 neighbours of the defaults.
max_features: 440
grid_cell_px: 30
