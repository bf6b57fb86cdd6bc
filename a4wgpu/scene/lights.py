"""Which point lights reach the shaders: none of zero intensity, and at most
``MAX_POINT_LIGHTS``, the strongest at the scene's objects.

A light's strength at the scene is the largest irradiance it could bring to a drawn object:
its brightest channel over ``d² + r²`` for the object nearest in that sense, with ``d`` the
distance from the light to the object's bounding sphere (0 inside it) and ``r`` that sphere's
radius (the world matrix's largest stretch: a unit-radius mesh about the origin, as the
generated ones are).  The ``r²`` keeps a light inside an object finite and ranks lights that
touch small objects below lights near large ones.  The lights kept stay in file order, so a
scene of 16 lights or fewer renders as before.
"""

from __future__ import annotations

import numpy as np

from .model import MAX_POINT_LIGHTS, Light, SceneObject


def strength(light: Light, drawn: list[SceneObject]) -> float:
    """``light``'s largest irradiance at one of the ``drawn`` objects (its brightest channel
    alone when nothing is drawn)."""
    peak = max(light.intensity)
    if not drawn:
        return peak
    best = 0.0
    for obj in drawn:
        radius = float(np.linalg.norm(obj.world[:3, :3], 2))
        gap = max(float(np.linalg.norm(light.position - obj.world[:3, 3])) - radius, 0.0)
        denominator = gap * gap + radius * radius
        best = max(best, peak / denominator if denominator > 0 else np.inf)
    return best


def select_lights(
    lights: list[Light], objects: list[SceneObject]
) -> tuple[list[Light], list[Light], list[str]]:
    """(kept, dropped, warnings): zero-intensity lights dropped silently (they add nothing),
    then, beyond ``MAX_POINT_LIGHTS``, the weakest at the scene, with a warning naming them."""
    dark = [light for light in lights if max(abs(c) for c in light.intensity) == 0.0]
    lit = [light for light in lights if max(abs(c) for c in light.intensity) != 0.0]
    warnings = []
    dropped = list(dark)
    if len(lit) > MAX_POINT_LIGHTS:
        drawn = [o for o in objects if o.mesh is not None]
        ranked = sorted(range(len(lit)), key=lambda i: -strength(lit[i], drawn))  # stable
        keep = set(ranked[:MAX_POINT_LIGHTS])
        weak = [light for i, light in enumerate(lit) if i not in keep]
        warnings.append(
            f"{len(lit)} point lights, but at most {MAX_POINT_LIGHTS} reach a shader; keeping "
            f"the strongest at the scene's objects, ignoring {', '.join(w.name for w in weak)}"
        )
        dropped += weak
        lit = [light for i, light in enumerate(lit) if i in keep]
    return lit, dropped, warnings
