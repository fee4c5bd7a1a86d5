"""The hunting study (issue 3): drives the wheelset FMU from fmpy to reproduce the paper's
figures, compute critical speeds by several methods and map them over damper parameters.

Modules (the FMU wrapper is wheelset_hunting.fmu):
- the measurements, each module one concern, all gathered in `analysis`: `settings`
  (`Settings`), `simulator` (the vehicles run, `WheelsetFmu`), `growth` (growth rates, the
  simulated critical speed of linear laws), `cycles` (a chunk's amplitudes), `settling` (runs
  until the motion settles), `limits` (bifurcation sweeps, limit speeds), `coexisting` (the
  nonlinear critical speed, the unstable cycle), `linear` (the linearised model in Python),
  `spectra` (spectra and loops);
- `options`: what the study's commands take (`Options`) and the study's case choices;
  `checks`: what the commands check before any sweep (the user's values on the FMU, what a
  map can vary);
- `paper`: the paper's cases, specs and tables; `tasks` (the units of work, pure functions
  of a JSON-able spec), `runner` (serial or dask execution with an on-disk cache);
- `reproduction`: the reproduction and the map (`wheelset-hunting study`, `map`);
- `figures` and `report` (the figures and the markdown reports), `compare` (the CSVs of two
  runs against each other);
- `contact`: the contact study of issue 12, saturated creep and a flange
  (`wheelset-hunting contact`).
"""
