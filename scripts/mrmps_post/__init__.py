"""Readers and helpers for mrmps run directories (docs/output.md).

One module per concern:
  fields      field files OUTDIR/fields/NNNNNN.h5, their times, the nearest frame, crash.h5,
              checkpoints
  series      OUTDIR/series.h5 (probes, gauges, bodies)
  summary     OUTDIR/summary.json, the end-of-run record (solver_log reads the same numbers
              from the log of a run that has no summary.json)
  records     one flat row per run (bench, scaling and sweep tables) from a summary
  case        parameters and geometry of a run from OUTDIR/resolved.yaml
  validation  the experimental CSV files (default directory ../shared/validation)
  gauges      the water level of a gauge computed from a field file (the solver's definition)
  signals     peaks and running means of time series
  sweeps      the combinations of a parameter sweep and its task directories
  plotting    particles drawn to scale (matplotlib)

Scripts in scripts/ import it as `import mrmps_post` (their own directory is on sys.path);
elsewhere put scripts/ on PYTHONPATH. Importing the package imports no module: import the one
you need (`from mrmps_post import fields`).
"""
