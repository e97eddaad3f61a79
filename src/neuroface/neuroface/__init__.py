"""neuroface: shared helpers (paths, assets, config) and the `neuroface` command line."""
