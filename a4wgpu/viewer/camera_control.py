"""The viewer's camera controller: the course's keymap as pure state, with no window or GPU.

Every motion is in the camera's own frame (the camera looks down its local −Z with +Y up):

=================  ==========================================================================
W / S              forward / back (local −Z / +Z) at ``MOVE_SPEED`` units per second
A / D              left / right (local −X / +X)
Space / Shift      up / down (local +Y / −Y); rendercanvas names both Shift keys ``Shift``
arrows             pitch (Up/Down about local +X) and yaw (Left/Right about local +Y) at
                   ``TURN_SPEED`` degrees per second
Q / E              roll (about local +Z: Q tilts the camera's up to the left)
left drag          yaw and pitch by ``DRAG_DEGREES_PER_PIXEL`` (drag right looks right)
O / F              orbit mode (rotations pivot about the world origin) / fly mode (about the eye)
scroll             zoom: move along local −Z by ``ZOOM_STEP`` units per wheel notch
= or + / −        exposure ×/÷ ``EXPOSURE_STEP`` (the keys, wherever the layout puts + and −;
                   the keypad's too).  Shift held for ``+`` is a modifier there, not "down":
                   the press undoes the motion Shift began and Shift moves no further until
                   it is pressed again
R                  back to the scene's camera and exposure
=================  ==========================================================================

The controller only reads the parsed scene camera; ``camera()`` returns a new ``Camera`` built
with ``dataclasses.replace`` (the scene is never mutated).  Time comes in as ``update(dt)``, so
tests drive it deterministically.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..scene.model import Camera

MOVE_SPEED = 5.0  # units per second (the course framework's value)
TURN_SPEED = 100.0  # degrees per second
DRAG_DEGREES_PER_PIXEL = 0.25
ZOOM_STEP = 0.5  # units per wheel notch
WHEEL_NOTCH = 100.0  # rendercanvas reports one notch of a mouse wheel as dy = ±100
EXPOSURE_STEP = 2.0**0.25  # a quarter stop per key press

# Held keys → direction in camera space (x right, y up, z back).
MOVE_KEYS: dict[str, tuple[float, float, float]] = {
    "w": (0.0, 0.0, -1.0),
    "s": (0.0, 0.0, 1.0),
    "a": (-1.0, 0.0, 0.0),
    "d": (1.0, 0.0, 0.0),
    " ": (0.0, 1.0, 0.0),
    "shift": (0.0, -1.0, 0.0),
}
# Held keys → rotation axis in camera space (positive angle, right-handed).
TURN_KEYS: dict[str, tuple[float, float, float]] = {
    "arrowup": (1.0, 0.0, 0.0),
    "arrowdown": (-1.0, 0.0, 0.0),
    "arrowleft": (0.0, 1.0, 0.0),
    "arrowright": (0.0, -1.0, 0.0),
    "q": (0.0, 0.0, 1.0),
    "e": (0.0, 0.0, -1.0),
}
# rendercanvas's glfw backend names a key chr(GLFW key code): "+" arrives as its unshifted "=",
# and the keypad's + and − (codes 334 and 333) as two Latin letters.
EXPOSURE_UP_KEYS = frozenset({"+", "=", chr(334).lower()})
EXPOSURE_DOWN_KEYS = frozenset({"-", "_", chr(333).lower()})


def normalize_key(key: str) -> str:
    """One name per physical key: letters lower case (Shift makes rendercanvas send "W")."""
    return key.lower()


def rotation(axis: np.ndarray, degrees: float) -> np.ndarray:
    """4×4 rotation by ``degrees`` about the unit ``axis`` (Rodrigues)."""
    x, y, z = axis
    t = math.radians(degrees)
    c, s, k = math.cos(t), math.sin(t), 1.0 - math.cos(t)
    m = np.eye(4)
    m[:3, :3] = [
        [c + x * x * k, x * y * k - z * s, x * z * k + y * s],
        [y * x * k + z * s, c + y * y * k, y * z * k - x * s],
        [z * x * k - y * s, z * y * k + x * s, c + z * z * k],
    ]
    return m


def translation(offset: np.ndarray) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = offset
    return m


class CameraController:
    """Turns key, drag and wheel input plus elapsed time into a camera; no I/O of its own."""

    def __init__(self, camera: Camera):
        self.home = camera
        self.world = camera.world.astype(np.float64).copy()
        self.exposure = float(camera.exposure)
        self.orbit = False
        self.held: set[str] = set()
        self._drag_from: tuple[float, float] | None = None
        # The pose when Shift went down with nothing else moving: an exposure key pressed
        # while Shift is held (Shift+= is "+") returns there.
        self._before_shift: np.ndarray | None = None

    # -- state

    def camera(self) -> Camera:
        """The scene camera with the controller's pose and exposure (a new object)."""
        return dataclasses.replace(self.home, world=self.world.copy(), exposure=self.exposure)

    @property
    def position(self) -> np.ndarray:
        return self.world[:3, 3].copy()

    @property
    def moving(self) -> bool:
        """Whether a held key animates the camera (the window then draws continuously)."""
        return any(k in MOVE_KEYS or k in TURN_KEYS for k in self.held)

    def reset(self, camera: Camera | None = None) -> None:
        """Back to ``camera`` (default: the scene's), keeping fly/orbit mode."""
        if camera is not None:
            self.home = camera
        self.world = self.home.world.astype(np.float64).copy()
        self.exposure = float(self.home.exposure)

    def set_home(self, camera: Camera) -> None:
        """A reloaded scene's camera becomes the target of R; the current view is kept."""
        self.home = camera

    # -- input

    def key_down(self, key: str) -> str | None:
        """Press ``key``; returns the name of a one-shot action it did, else None."""
        key = normalize_key(key)
        if key in MOVE_KEYS or key in TURN_KEYS:
            alone = key == "shift" and not self.moving
            self._before_shift = self.world.copy() if alone else None
        self.held.add(key)
        if key in EXPOSURE_UP_KEYS or key in EXPOSURE_DOWN_KEYS:
            self._shift_as_modifier()
        if key == "o":
            self.orbit = True
            return "orbit"
        if key == "f":
            self.orbit = False
            return "fly"
        if key == "r":
            self.reset()
            return "reset"
        if key in EXPOSURE_UP_KEYS:
            self.exposure *= EXPOSURE_STEP
            return "exposure"
        if key in EXPOSURE_DOWN_KEYS:
            self.exposure /= EXPOSURE_STEP
            return "exposure"
        return None

    def key_up(self, key: str) -> None:
        self.held.discard(normalize_key(key))

    def _shift_as_modifier(self) -> None:
        if "shift" not in self.held:
            return
        self.held.discard("shift")
        if self._before_shift is not None:
            self.world = self._before_shift
            self._before_shift = None

    def pointer_down(self, x: float, y: float, button: int) -> None:
        if button == 1:
            self._drag_from = (x, y)

    def pointer_up(self, button: int) -> None:
        if button == 1:
            self._drag_from = None

    def pointer_move(self, x: float, y: float) -> None:
        """A left drag of (dx, dy) pixels yaws by −dx and pitches by −dy times the sensitivity."""
        if self._drag_from is None:
            return
        self._before_shift = None
        dx, dy = x - self._drag_from[0], y - self._drag_from[1]
        self._drag_from = (x, y)
        self.rotate(np.array([-dy, -dx, 0.0]) * DRAG_DEGREES_PER_PIXEL)

    def wheel(self, dy: float) -> None:
        """Scrolling up (rendercanvas dy < 0) moves forward, ``ZOOM_STEP`` per notch."""
        self._before_shift = None
        notches = -dy / WHEEL_NOTCH
        self.translate(np.array([0.0, 0.0, -ZOOM_STEP * notches]))

    # -- motion

    def update(self, dt: float) -> None:
        """Advance held keys by ``dt`` seconds: translation first, then rotation."""
        if dt <= 0:
            return
        move = sum((np.array(MOVE_KEYS[k]) for k in self.held if k in MOVE_KEYS), np.zeros(3))
        turn = sum((np.array(TURN_KEYS[k]) for k in self.held if k in TURN_KEYS), np.zeros(3))
        if move.any():
            self.translate(move * (MOVE_SPEED * dt))
        if turn.any():
            self.rotate(turn * (TURN_SPEED * dt))

    def translate(self, local: np.ndarray) -> None:
        """Move by ``local``: camera-space directions, world units (even if the camera's world
        matrix carries a scale); the orientation is unchanged."""
        axes = self.world[:3, :3] / np.linalg.norm(self.world[:3, :3], axis=0)
        self.world = translation(axes @ np.asarray(local, dtype=np.float64)) @ self.world

    def rotate(self, local_degrees: np.ndarray) -> None:
        """Rotate by the camera-space rotation vector ``local_degrees`` (axis × angle).

        Fly mode turns about the eye.  Orbit mode applies the same rotation about the world
        origin (axes still the camera's), so a camera aimed at the origin keeps aiming at it.
        """
        angle = float(np.linalg.norm(local_degrees))
        if angle == 0.0:
            return
        local = rotation(np.asarray(local_degrees) / angle, angle)
        if not self.orbit:
            self.world = self.world @ local
            return
        # The camera-space rotation expressed in world axes, pivoting at the origin.
        frame = np.eye(4)
        frame[:3, :3] = self.world[:3, :3]
        self.world = frame @ local @ np.linalg.inv(frame) @ self.world
