"""The analytic solver's data array (kinopt.analytic.data): offsets from sizes, and pack and
settings writing each field where the compiled solve reads it."""

from __future__ import annotations

import numpy as np

from kinopt.analytic import data
from kinopt.analytic.limits import limit_arcs


def test_a_layout_hands_out_consecutive_offsets() -> None:
    layout = data.Layout()
    assert [layout.take(3), layout.take(1), layout.take(9)] == [0, 3, 4]
    assert layout.end == 13


def test_pack_writes_each_field_at_its_offset(rng) -> None:
    n = 7
    h, p, rt = rng.normal(size=(n, 3)), rng.normal(size=(n + 1, 3)), rng.normal(size=(3, 3))
    lower, upper = -rng.uniform(1, 3, size=n), rng.uniform(1, 3, size=n)
    sizes = {"dh": (6, 3), "do": (6, 3), "dp": (7, 3), "c0": 3, "s": 3, "pt": 3, "drt": (3, 3)}
    six = {k: rng.normal(size=size) for k, size in sizes.items()}
    axis, point, tip = rng.normal(size=3), rng.normal(size=3), np.eye(4)
    tip[:3, 3] = rng.normal(size=3)
    held = 6
    g = data.pack(h, p, rt, lower, upper, held, family=1, position=2, reversed_=True,
                  axis=axis, point=point, tip=tip, **six)  # fmt: skip
    assert g.shape == (data.SIZE,)
    assert (g[data.N], g[data.HELD], g[data.FAMILY], g[data.POSITION], g[data.REVERSED]) == (
        n, held, 1, 2, 1)
    np.testing.assert_array_equal(g[data.H : data.H + 3 * n], h.ravel())
    np.testing.assert_array_equal(g[data.P : data.P + 3 * (n + 1)], p.ravel())
    np.testing.assert_array_equal(g[data.RT : data.RT + 9], rt.ravel())
    np.testing.assert_array_equal(g[data.LOWER : data.LOWER + n], lower)
    np.testing.assert_array_equal(g[data.UPPER : data.UPPER + n], upper)
    for at, name in ((data.DH, "dh"), (data.DO, "do"), (data.DP, "dp"), (data.DC0, "c0"),
                     (data.DS, "s"), (data.DPT, "pt"), (data.DRT, "drt")):  # fmt: skip
        np.testing.assert_array_equal(g[at : at + six[name].size], six[name].ravel())
    np.testing.assert_array_equal(g[data.HA : data.HA + 3], axis)
    np.testing.assert_array_equal(g[data.HO : data.HO + 3], point)
    np.testing.assert_array_equal(g[data.MR : data.MR + 9], tip[:3, :3].ravel())
    np.testing.assert_array_equal(g[data.MP : data.MP + 3], tip[:3, 3])
    order = list(range(6))[::-1]  # (the six free joints, reversed)
    np.testing.assert_array_equal(g[data.DARC : data.DARC + 18],
                                  limit_arcs(lower[order], upper[order]).ravel())  # fmt: skip
    out = data.settings(g, steps=-128, weight=0.5, held=0.25)
    assert (out[data.STEPS], out[data.WEIGHT], out[data.HELD_AT]) == (-128, 0.5, 0.25)
    assert not out.flags.writeable and g[data.WEIGHT] == 1.0  # (a copy; pack's weight 1)
