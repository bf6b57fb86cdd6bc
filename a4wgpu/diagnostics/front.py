"""The report's Pareto front: which points no other beats beyond the noise of both
measurements (RMSE beyond the reference's uncertainty, time beyond both interquartile
ranges), their ties, and the same front per object (what is measured: ``sweep.py``)."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from .sweep import PointResult, Reference


def clearly_faster(o: PointResult, r: PointResult) -> bool:
    """``o`` is faster than ``r`` by more than both spreads: its upper quartile lies below
    ``r``'s lower quartile (points without quartiles: their medians).  Quartiles, not the
    min–max: one slow frame under load moves a maximum, not a quartile."""

    def q(x: float, median: float) -> float:
        return x if np.isfinite(x) else median

    return q(o.steady_q3_s, o.steady_s) < q(r.steady_q1_s, r.steady_s)


def front_of(
    points: Sequence[PointResult], error: Callable[[PointResult], float], tolerance: float
) -> list[PointResult]:
    """The points (with a finite ``error``) that no other beats both in ``error`` by more than
    ``tolerance`` and in time beyond both spreads (the rule of :func:`mark_pareto`)."""
    pts = [r for r in points if np.isfinite(error(r))]
    return [
        r
        for r in pts
        if not any(
            error(o) < error(r) - tolerance and clearly_faster(o, r) for o in pts if o is not r
        )
    ]


def mark_object_fronts(results: Sequence[PointResult], ref: Reference) -> dict[str, str]:
    """Per object, the same front on its interior RMSE (tolerance: the reference's interior
    uncertainty on that object): each point's ``object_fronts`` lists the objects it is on
    the front of, where that front leaves some point out.  Returns, per object, one line:
    nothing moves its error beyond the uncertainty, or its best point and how many more are
    within the uncertainty of it (as repeatable as the errors)."""
    pts = [r for r in results if r.ok and np.isfinite(r.steady_s)]
    for r in results:
        r.object_fronts = []
    lines = {}
    for name in dict.fromkeys(ref.names):

        def err(r: PointResult, name: str = name) -> float:
            return r.objects.get(name, float("nan"))

        have = [r for r in pts if np.isfinite(err(r))]
        if not have:
            continue
        tol = ref.object_uncertainty.get(name, 0.0)
        errs = [err(r) for r in have]
        if max(errs) - min(errs) <= tol:
            lines[name] = (f"no point moves it beyond the reference's uncertainty "
                           f"({tol * 255:.3f}/255)")  # fmt: skip
            continue
        front = front_of(have, err, tol)
        if len(front) < len(have):  # a front that tells points apart: marked per point
            for r in front:
                r.object_fronts.append(name)
        ranked = sorted(have, key=err)
        near = sum(1 for r in ranked[1:] if err(r) <= err(ranked[0]) + tol)
        line = f"best {err(ranked[0]) * 255:.3f}/255: {ranked[0].knob} {ranked[0].value}"
        if near:
            line += f" (and {near} more within the uncertainty {tol * 255:.3f}/255 of it)"
        if len(front) == len(have):
            line += "; every point is on its front"
        lines[name] = line
    return lines


def mark_pareto(results: Sequence[PointResult], tolerance: float = 0.0) -> None:
    """Mark the Pareto front and its ties.  A point is *dominated* only by one that is better
    in RMSE by more than ``tolerance`` (the reference's uncertainty) **and** faster by more
    than both spreads (:func:`clearly_faster`); every other point is on the front.  Both
    conditions must hold because either alone flips with the noise: "not slower" between two
    points whose times overlap, or "faster" between two whose errors the reference cannot
    tell apart, is decided by a few slow frames.  The RMSE is a deterministic function of the
    render, so the only noisy test left compares points far apart in error, whose times
    differ by more than the spreads or not at all.

    Front points within ``tolerance`` of each other's RMSE are *tied*: the reference cannot
    rank them, so between them only time decides (see their medians and quartiles).  Ties are
    grouped from the lowest RMSE up — each group is the front points within ``tolerance`` of
    its best one — and lettered A, B, …; a point alone in its group gets no letter.  The
    groups depend on the RMSEs alone, so they are as repeatable as the front."""
    pts = [r for r in results if r.ok and np.isfinite(r.steady_s) and np.isfinite(r.rmse)]
    for r in results:
        r.pareto, r.tie = False, ""
    for r in front_of(pts, lambda r: r.rmse, tolerance):
        r.pareto = True
    left = sorted((r for r in pts if r.pareto), key=lambda r: r.rmse)
    letters = iter("ABCDEFGHIJKLMNOPQRSTUVWXYZ")
    while left:
        best = left[0]
        group = [r for r in left if r.rmse <= best.rmse + tolerance]
        left = [r for r in left if r.rmse > best.rmse + tolerance]
        if len(group) > 1:
            letter = next(letters, "Z")
            for r in group:
                r.tie = letter
    base = next((r for r in pts if r.knob == "baseline"), None)
    for r in pts:
        r.indistinguishable = (
            base is not None and r is not base and abs(r.rmse - base.rmse) <= tolerance
        )
