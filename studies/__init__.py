"""Load collectives of the LocoTrackWear FMU on Dask (``python -m studies.run``) and their
report (``python -m studies.report``); see docs/running.md, "Load collectives on Dask"."""
