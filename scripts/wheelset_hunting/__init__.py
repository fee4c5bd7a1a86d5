"""Python tools around the wheelset-hunting FMUs of this repository, as one package.

Modules:
- `cli`: the command line `wheelset-hunting`, a subcommand per job (`wheelset-hunting --help`).
- `paths`: where the FMUs, the reference binary and the outputs are in this checkout.
- `signals`: measurements on sampled signals (amplitude, frequency, refined peaks, energy
  per cycle of eq. 4, Prud'homme's limit).
- `laws`: the damper laws of section 3 of the paper and the paper's case settings.
- `fmu`: the one FMU wrapper (an FMU2Slave instance with named get/set, input ramps, output
  rates and the fast ctypes stepping of the study), and the FMUs' start values.
- `topology`: the bogie: two wheelsets and a frame, and the twelve connections between them.
- `coupling`: a generic fixed-step Jacobi master over named connections.
- `adaptive`: the generic error-controlled master (rollback of every unit).
- `bogie_cosim`: the bogie's co-simulation masters and the monolithic Rust reference.
- `bogie_ssp`: the bogie as an SSP 1.0 file, run by libcosim and by fmpy.
- `ecos`: the bogie run by the Ecos master (ecospy).
- `master_table`: every master of the bogie against the monolithic reference.
- `bogie_critical`: critical speeds of the bogie against the single wheelset, measured with
  the study's analysis on the Rust reference binary `bogie-reference`.
- `track`: the ORE/ERRI B176 lateral alignment as the track input.
- `cross_check`: the FMI cross-check layout of both FMUs, written and validated.
- `benchmark`: the default case in scipy and in fmpy, for the speed figures.
- `release`: what a released .fmu must carry (licenses, notices, version), checked.
- `study`: the hunting study that reproduces the paper (analysis, tasks, runner, report).
"""
