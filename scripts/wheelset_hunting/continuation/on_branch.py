"""Cycles read off a continued branch: the cycle at a given parameter (300 km/h, say), where
the stable branch crosses a level (0.1 mm of hunting, a limit), and the power of
(p - p_H) that the amplitude follows next to the Hopf point.

Each is solved, not interpolated: Newton at fixed parameter from the interpolation of the
two branch points around it (natural-parameter shooting, valid between two points with no
fold between them), with the continuation's own scaling and tolerance."""

from __future__ import annotations

import math

import numpy as np

from wheelset_hunting.continuation.branch import (Branch, BranchPoint, Continuation,
                                                  folds_next_to_stable, illinois)
from wheelset_hunting.continuation.shooting import NewtonFailed, Phase, at_parameter, newton


def cycles(branch: Branch) -> list[BranchPoint]:
    """The branch's cycles in arclength order (the Hopf point left out)."""
    return [p for p in branch.points if p.kind != "HB"]


def cycle_at(cont: Continuation, a: BranchPoint, b: BranchPoint, p: float,
             kind: str = "", depth: int = 0) -> BranchPoint:
    """The cycle at parameter `p` between the neighbouring cycles `a` and `b` of the branch.
    Where Newton fails from the interpolation (a long step of the continuation, many
    states), the cycle halfway from `a` is solved first and the step taken from there."""
    n = cont.flow.n
    w = (p - a.p) / (b.p - a.p) if b.p != a.p else 0.0
    x0 = a.x0 + w * (b.x0 - a.x0)
    guess = np.concatenate([x0, [a.T + w * (b.T - a.T), p]])
    sx = cont.scale[:n]
    phase = Phase.at(x0, cont.flow.rate(x0, p), sx)
    fixed = at_parameter(n, p / cont.scale[n + 1])
    try:
        sol = newton(cont.flow, guess, cont.scale, phase, fixed, tol=cont.s.newton_tol,
                     max_iter=12)
    except NewtonFailed:
        if depth >= 6:
            raise
        halfway = cycle_at(cont, a, b, 0.5 * (a.p + p), kind, depth + 1)
        return cycle_at(cont, halfway, b, p, kind, depth + 1)
    return cont._point(sol, fixed.gradient, 0.0, kind)  # no tangent: a point off the steps


def segments(branch: Branch, stable: bool | None = True):
    """Pairs of neighbouring cycles (a, b) of the given stability (None: any)."""
    pts = cycles(branch)
    for a, b in zip(pts, pts[1:]):
        if stable is None or (a.stable == stable and b.stable == stable):
            yield a, b


def stable_end(branch: Branch) -> BranchPoint | None:
    """The cycle where the branch's first stable part loses its stability otherwise than at
    a fold: a torus (NS), period doubling (PD) or branch point (BP), located or not. Beyond
    it the branch no longer carries the attractor (a torus, another branch of cycles) and
    says nothing of it; None if the stable part never ends so."""
    pts = cycles(branch)
    for a, b in zip(pts, pts[1:]):
        if a.stable and not b.stable and "LP" not in (a.kind, b.kind):
            # A located torus, doubling or branch point sits on |mu| = 1 itself, where the
            # stable flag is either: the end is that point.
            return a if a.kind in ("NS", "PD", "BP") else b
    return None


def stable_cycles_at(cont: Continuation, branch: Branch, p: float) -> list[BranchPoint]:
    """Every stable cycle of the branch at parameter `p` (several where stable parts overlap)."""
    found = []
    for a, b in segments(branch, True):
        if (a.p - p) * (b.p - p) <= 0 and a.p != b.p:
            try:
                found.append(cycle_at(cont, a, b, p, f"at {p:g}"))
            except NewtonFailed:
                continue
    return found


def cycle_between(cont: Continuation, a: BranchPoint, b: BranchPoint, w: float,
                  kind: str = "", depth: int = 0) -> BranchPoint:
    """The cycle on the hyperplane normal to the chord from `a` to `b` (scaled unknowns)
    through the point a fraction `w` along it: well posed wherever the branch is, near the
    Hopf point (where p hardly moves) and at a fold alike. Halved like `cycle_at` where
    Newton fails from the chord."""
    n, scale = cont.flow.n, cont.scale
    za = np.concatenate([a.x0, [a.T, a.p]]) / scale
    zb = np.concatenate([b.x0, [b.T, b.p]]) / scale
    zw = za + w * (zb - za)
    chord = (zb - za) / np.linalg.norm(zb - za)
    x0 = zw[:n] * scale[:n]
    phase = Phase.at(x0, cont.flow.rate(x0, zw[n + 1] * scale[n + 1]), scale[:n])
    try:
        sol = newton(cont.flow, zw * scale, scale, phase,
                     lambda z: (float(chord @ (z - zw)), chord), tol=cont.s.newton_tol,
                     max_iter=12)
    except NewtonFailed:
        if depth >= 6 or w <= 0.0:
            raise
        halfway = cycle_between(cont, a, b, 0.5 * w, kind, depth + 1)
        return cycle_between(cont, halfway, b, 0.5 * w / (1 - 0.5 * w), kind, depth + 1)
    return cont._point(sol, chord, 0.0, kind)


def lowest_stable_level(cont: Continuation, branch: Branch, key: str, level: float,
                        tol: float = 1e-5) -> BranchPoint | None:
    """The cycle of lowest parameter where the stable branch crosses `level` of `key`
    (amplitude_y, max_Y, ...): regula falsi (Illinois) along the chord of the segment that
    brackets it (`cycle_between`), to steps of p below `tol`; a stable part that begins at
    a fold already above the level: that fold. None if the stable branch stays below it."""
    best = None
    pts = cycles(branch)
    for a in folds_next_to_stable(pts):
        # A fold opening a stable part above the level (the branch jumps onto it).
        if getattr(a, key) > level and (best is None or a.p < best.p):
            best = a
    for a, b in segments(branch, True):
        ga, gb = getattr(a, key) - level, getattr(b, key) - level
        if ga * gb > 0 or ga == gb or (best is not None and min(a.p, b.p) >= best.p):
            continue
        point = _level_crossing(cont, a, b, key, level, (ga, gb), tol)
        if point is not None and (best is None or point.p < best.p):
            best = point
    return best


def _level_crossing(cont, a, b, key, level, g_ends, tol) -> BranchPoint | None:
    """The cycle between `a` and `b` where `key` is `level` (`lowest_stable_level`), to steps
    of p below `tol`; where Newton fails on the way, the last cycle solved."""

    def level_at(w):
        try:
            point = cycle_between(cont, a, b, w, f"level {key}")
        except NewtonFailed:
            return None
        return getattr(point, key) - level, point

    previous = math.inf

    def settled(lo, hi, g, point):
        nonlocal previous
        if abs(point.p - previous) < tol or g == 0:
            return True
        previous = point.p
        return False

    return illinois(level_at, (0.0, 1.0), g_ends, steps=40, done=settled)


def hopf_exponent(branch: Branch, first: int = 1, second: int = 2) -> float:
    """beta in amplitude_y ~ |p - p_H|^beta next to the Hopf point, from two cycles of the
    branch (by default the second starting one, 0.2 mm of y at the phase point, and the
    first continued one; the 0.02 mm cycle lies so close to p_H for a cubic law, ~1e-6 m/s,
    that the Hopf point's own error shows in it):
    log(A2/A1) / log(|p2 - p_H| / |p1 - p_H|). nan without a Hopf point or cycles."""
    pts = cycles(branch)
    if branch.hopf is None or len(pts) <= max(first, second):
        return math.nan
    a, b = pts[first], pts[second]
    da, db = abs(a.p - branch.hopf.p), abs(b.p - branch.hopf.p)
    if da == 0 or db == 0 or da == db:
        return math.nan
    return math.log(b.amplitude_y / a.amplitude_y) / math.log(db / da)


def fold_between(cont: Continuation, a: BranchPoint, b: BranchPoint, tol: float = 1e-4,
                 kind: str = "LP") -> BranchPoint:
    """The turning point of the branch between neighbours `a` and `b` whose tangents point
    in opposite directions of p: golden-section search along the chord (`cycle_between`)
    for the extreme of p, to `tol` of the chord. Works at a corner of the branch (a cycle
    that grazes the flange turns the branch there with a jump of its tangent), where the
    test function of a smooth fold, the tangent's p-component, has no zero to converge on."""
    lowest = a.tangent_p < 0  # coming down in p: the turn is a minimum
    sign = 1.0 if lowest else -1.0
    golden = (math.sqrt(5) - 1) / 2
    lo, hi = 0.0, 1.0
    c, d = hi - golden * (hi - lo), lo + golden * (hi - lo)
    pc, pd = cycle_between(cont, a, b, c, kind), cycle_between(cont, a, b, d, kind)
    while hi - lo > tol:
        if sign * pc.p < sign * pd.p:
            hi, d, pd = d, c, pc
            c = hi - golden * (hi - lo)
            pc = cycle_between(cont, a, b, c, kind)
        else:
            lo, c, pc = c, d, pd
            d = lo + golden * (hi - lo)
            pd = cycle_between(cont, a, b, d, kind)
    best = min((a, b, pc, pd), key=lambda q: sign * q.p)
    return best if best.kind == kind else _as_kind(best, kind)


def _as_kind(point: BranchPoint, kind: str) -> BranchPoint:
    from dataclasses import replace

    return replace(point, kind=kind)


def complete_folds(cont: Continuation, branch: Branch) -> list[BranchPoint]:
    """Folds the continuation passed without locating them (its Newton failed at a kink):
    between two neighbouring cycles whose tangents' p-components differ in sign with no LP
    between them, the turning point (`fold_between`) is inserted into the branch as an LP
    point. Returns those added."""
    added = []
    k = 0
    while k + 1 < len(branch.points):
        a, b = branch.points[k], branch.points[k + 1]
        if (a.kind == "" and b.kind == "" and math.isfinite(a.tangent_p)
                and math.isfinite(b.tangent_p) and a.tangent_p * b.tangent_p < 0):
            try:
                fold = fold_between(cont, a, b)
            except NewtonFailed:
                fold = _as_kind(min(a, b, key=lambda q: q.p if a.tangent_p < 0 else -q.p), "LP")
            branch.points.insert(k + 1, fold)
            added.append(fold)
            k += 1
        k += 1
    return added
