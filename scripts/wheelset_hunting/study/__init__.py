"""The hunting study (issue 3): drives the wheelset FMU from fmpy to reproduce the paper's
figures, compute critical speeds by several methods and map them over damper parameters.

Modules (the FMU wrapper is wheelset_hunting.fmu): `analysis` (growth rates,
bisection, steady amplitudes, bifurcation sweeps, spectra, loops), `tasks` (the units of work,
pure functions of a JSON-able spec), `runner` (serial or dask execution with an on-disk cache),
`report` (figures and the markdown report), `contact` (the contact study of issue 12:
saturated creep and a flange, `scripts/study.py contact`).
"""
