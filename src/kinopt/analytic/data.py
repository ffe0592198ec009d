"""The analytic solver's data: one flat float64 array a chain (:func:`pack`, with a solver's
settings: :func:`settings`), its fields' offsets derived from their sizes (:class:`Layout`),
read by the compiled solve of :mod:`kinopt.analytic.kernel`."""

from __future__ import annotations

import numpy as np

from kinopt._validate import FloatArray
from kinopt.analytic.limits import limit_arcs

__all__ = ["SIZE", "Layout", "pack", "settings"]


class Layout:
    """Offsets of consecutive fields, handed out in order: ``take(size)`` returns the next
    field's offset and moves past its ``size`` entries; ``end`` is the size of all so far.
    (A layout is written as its fields' sizes, never as offsets worked out by hand.)"""

    def __init__(self) -> None:
        self.end = 0

    def take(self, size: int) -> int:
        at, self.end = self.end, self.end + size
        return at


# The layout of the data array (:func:`pack`): the chain (n <= 7 joints) for FK and limits,
# then the 6R decomposition, then the held joint's axis line and the tip at q = 0, then a
# solver's settings (:func:`settings`).
_data = Layout()
N = _data.take(1)  # joints
HELD = _data.take(1)  # the held joint of a 7-joint chain
FAMILY = _data.take(1)  # FAMILY_THREE_PARALLEL or FAMILY_WRIST
POSITION = _data.take(1)  # the wrist's position (spherical_wrist.POSITION_*)
REVERSED = _data.take(1)  # the 6R decomposition runs tip to base
H = _data.take(3 * 7)  # the joint axes h (7, 3)
P = _data.take(3 * 8)  # the joint points p (8, 3)
RT = _data.take(9)  # the tip's rotation at q = 0
LOWER = _data.take(7)  # joint limits (+-inf where none)
UPPER = _data.take(7)
DH = _data.take(3 * 6)  # the 6R decomposition: its axes,
DO = _data.take(3 * 6)  # origins,
DP = _data.take(3 * 7)  # points,
DC0 = _data.take(3)  # the family's constants
DS = _data.take(3)
DPT = _data.take(3)  # the tip point
DRT = _data.take(9)  # and rotation
HA = _data.take(3)  # the held joint's axis
HO = _data.take(3)  # and a point on it
MR = _data.take(9)  # M, the tip at q = 0: its rotation
MP = _data.take(3)  # and position
DARC = _data.take(18)  # the limits' arcs in the 6R decomposition's joint order (limit_arcs)
STEPS = _data.take(1)  # the held joint's search (0 none, > 0 spread, < 0 nearest)
WEIGHT = _data.take(1)  # the rotation error's weight in the cost
HELD_AT = _data.take(1)  # the held joint's angle where there is no search
SIZE = _data.end


def pack(
    h: FloatArray, p: FloatArray, rt: FloatArray, lower: FloatArray, upper: FloatArray,
    held: int, family: int, position: int, reversed_: bool, dh: FloatArray, do: FloatArray,
    dp: FloatArray, c0: FloatArray, s: FloatArray, pt: FloatArray, drt: FloatArray,
    axis: FloatArray, point: FloatArray, tip: FloatArray,
) -> FloatArray:  # fmt: skip
    """The data array of the module text (limits: +-inf where a joint has none)."""
    n = h.shape[0]
    g = np.zeros(SIZE)
    g[N], g[HELD], g[FAMILY], g[POSITION], g[REVERSED] = n, held, family, position, reversed_
    g[H : H + 3 * n] = h.ravel()
    g[P : P + 3 * (n + 1)] = p.ravel()
    g[RT : RT + 9] = rt.ravel()
    g[LOWER : LOWER + n], g[UPPER : UPPER + n] = lower, upper
    six = [j for j in range(n) if j != held]
    order = six[::-1] if reversed_ else six
    g[DARC : DARC + 18] = limit_arcs(lower[order], upper[order]).ravel()
    for at, a in ((DH, dh), (DO, do), (DP, dp), (DC0, c0), (DS, s), (DPT, pt), (DRT, drt),
                  (HA, axis), (HO, point), (MR, tip[:3, :3]), (MP, tip[:3, 3])):  # fmt: skip
        g[at : at + a.size] = a.ravel()
    g[WEIGHT] = 1.0
    return g


def settings(g: FloatArray, steps: int = 0, weight: float = 1.0, held: float = 0.0) -> FloatArray:
    """A read-only copy of the data array g with a solver's settings: ``steps`` the held
    joint's search (0: none, > 0 spread, < 0 nearest: :func:`solve_kernel`), ``weight``
    the rotation error's in the cost, ``held`` the held joint's angle [rad] where there is
    no search (a 7-joint chain)."""
    out = g.copy()
    out[STEPS], out[WEIGHT], out[HELD_AT] = steps, weight, held
    out.setflags(write=False)
    return out
