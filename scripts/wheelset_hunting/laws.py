"""The damper laws of section 3 of the paper, as start values of the wheelset FMU's
parameters, and the paper's case settings (deliberate choices, not FMU defaults)."""

from __future__ import annotations

PAPER_Y0 = 0.005
"""The paper's initial lateral displacement y(0) = 5 mm (section 3), everything else at rest."""
V_300 = 300 / 3.6
"""300 km/h in m/s: the paper's high speed (printed 83.3 m/s)."""


def damper(c=0.0, a=0.0, alpha=0.0, beta=1.0, eps=0.0):
    """Start values setting both dampers (x and y) to the law of eq. (4)."""
    law = {"c": c, "a": a, "alpha": alpha, "beta": beta, "eps": eps}
    return {f"damper_{side}.{k}": v for side in "xy" for k, v in law.items()}


# The four laws of section 3 (the power law twice: alpha = 1 as listed, alpha = 0 as eq. 6).
LAWS = {
    "none": damper(),
    "linear": damper(c=1e4),
    "power": damper(a=1e5, alpha=1.0, beta=2.0),
    "power_alpha0": damper(a=1e5, alpha=0.0, beta=2.0),
    "displacement": damper(c=500.0, a=6e8, alpha=1.1, beta=2.0, eps=1.0),
}


def law_values(law: str, chi: float) -> dict:
    """Start values of one damper law at creep coefficient chi."""
    return {"chi": float(chi), **LAWS[law]}
