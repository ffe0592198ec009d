"""The seed write-up's story (docs/seed.md): its cases recomputed (:mod:`~kinopt.seed.demo`,
what ``kinopt demo`` prints) and non-convexity made visible (:mod:`~kinopt.seed.convexity`:
the convexity gap, the local-minima census, every solution's basin)."""
