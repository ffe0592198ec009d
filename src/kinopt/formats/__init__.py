"""File formats: TOML task files for ``kinopt solve`` (:mod:`~kinopt.formats.taskfile`) and
run files of timed configurations for ``kinopt view --play`` (:mod:`~kinopt.formats.runfile`)."""
