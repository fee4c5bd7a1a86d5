"""The bogie, stated once: two instances of the wheelset FMU (`front` at +a, `rear` at -a)
on the bogie-frame FMU (`frame`), and the twelve connections between them. The generic
master (`coupling`), the bogie masters (`bogie_cosim`) and the `.ssp` writer (`bogie_ssp`)
all read it from here.

Each wheelset gets the frame motion at its place, the frame's outputs `<side>_y, _yd, _psi,
_psid` (`y_f +/- a*psi_f`, ...), on its inputs `frame_y, _yd, _psi, _psid`; its reactions
`frame_force_y`, `frame_moment_z` go to the frame's inputs `<side>_force_y`,
`<side>_moment_z`. The reactions depend directly on the frame motion (the primary springs and
dampers act on the motion relative to the frame); the frame's outputs are states only, so
there is no algebraic loop.
"""

from __future__ import annotations

from dataclasses import dataclass

from wheelset_hunting.paths import FRAME_FMU, WHEELSET_FMU

SIDES = {"front": 1.0, "rear": -1.0}
"""The wheelsets and the sign of their position +/-a along the frame."""
FRAME = "frame"
MOTION = ("y", "yd", "psi", "psid")
"""The frame motion handed to a wheelset: lateral displacement, its rate, yaw, its rate."""
REACTIONS = ("force_y", "moment_z")
"""The reactions of a wheelset's primary suspension on the frame."""
FRAME_STATES = ("y", "yd", "psi", "psid")
"""The frame's own outputs: the motion of its centre."""


def wheelset_inputs() -> list[str]:
    """The wheelset FMU's inputs for the frame motion: frame_y, frame_yd, ..."""
    return [f"frame_{m}" for m in MOTION]


def wheelset_reactions() -> list[str]:
    """The wheelset FMU's outputs of the reactions: frame_force_y, frame_moment_z."""
    return [f"frame_{r}" for r in REACTIONS]


def frame_motion_at(side: str) -> list[str]:
    """The frame FMU's outputs of its motion at one wheelset: front_y, front_yd, ..."""
    return [f"{side}_{m}" for m in MOTION]


def frame_reactions_at(side: str) -> list[str]:
    """The frame FMU's inputs of one wheelset's reactions: front_force_y, front_moment_z."""
    return [f"{side}_{r}" for r in REACTIONS]


@dataclass(frozen=True)
class Connection:
    """One output of one component to one input of another."""

    source: str
    output: str
    target: str
    input: str

    @classmethod
    def parse(cls, source: str, target: str) -> "Connection":
        """From "unit.output", "unit.input"."""
        (a, out), (b, inp) = source.split(".", 1), target.split(".", 1)
        return cls(a, out, b, inp)


def connections() -> list[Connection]:
    """The bogie's 12 connections, per wheelset: the frame motion to it, then its reactions
    to the frame."""
    links = []
    for side in SIDES:
        links += [Connection(FRAME, out, side, inp)
                  for out, inp in zip(frame_motion_at(side), wheelset_inputs())]
        links += [Connection(side, out, FRAME, inp)
                  for out, inp in zip(wheelset_reactions(), frame_reactions_at(side))]
    return links


def fmu_files(wheelset_fmu=WHEELSET_FMU, frame_fmu=FRAME_FMU) -> dict[str, object]:
    """The FMU of each component."""
    return {**{side: wheelset_fmu for side in SIDES}, FRAME: frame_fmu}
