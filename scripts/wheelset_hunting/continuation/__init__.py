"""Numerical continuation of the hunting branch of periodic orbits on a Co-Simulation FMU,
through FMI alone (issue 27): the flow map (one DoStep per period), periodic orbits by single
shooting with Floquet multipliers, the equilibrium's Hopf point from the FMU's directional
derivatives, and pseudo-arclength continuation with folds, period doubling, Neimark-Sacker
points and limit crossings located on the branch.

    flow = FlowMap(fmu_path, law_values("displacement", 100.0), parameter="v")
    branch = continue_branch(flow, limits={"amplitude_y": 0.005, "max_Y": 35e3})
    branch.nonlinear_critical(), branch.folds, branch.to_csv("branch.csv")
"""

from wheelset_hunting.continuation.branch import (Branch, BranchPoint, Continuation,
                                                  ContinuationSettings, continue_branch)
from wheelset_hunting.continuation.flow import (SHOOTING_TOLERANCE, FlowMap, OrbitStates,
                                                orbit_states, spread, variables_named)
from wheelset_hunting.continuation.hopf import HopfPoint, equilibrium, hopf_point
from wheelset_hunting.continuation.shooting import floquet, linearise, newton

__all__ = ["Branch", "BranchPoint", "Continuation", "ContinuationSettings", "continue_branch",
           "SHOOTING_TOLERANCE", "FlowMap", "OrbitStates", "orbit_states", "spread",
           "variables_named", "HopfPoint", "equilibrium", "hopf_point", "floquet",
           "linearise", "newton"]
