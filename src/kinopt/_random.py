"""A tiny counter-based random generator for compiled kernels (SplitMix64).

Numba's own ``np.random`` keeps one hidden state per thread, which makes seeded restarts
depend on thread scheduling in a parallel batch. SplitMix64 (Steele, Lea & Flood, 2014) is a
pure function of (seed, counter): every target of a batch draws its own reproducible stream.
"""

from __future__ import annotations

import numpy as np
from numba import uint64

from kinopt._intrinsics import float_bits
from kinopt._jit import kernel
from kinopt._validate import FloatArray

_GOLDEN = uint64(0x9E3779B97F4A7C15)
_M1 = uint64(0xBF58476D1CE4E5B9)
_M2 = uint64(0x94D049BB133111EB)


@kernel
def splitmix64(state: np.uint64) -> tuple[np.uint64, np.uint64]:
    """One SplitMix64 step: returns (new state, 64 random bits)."""
    state = uint64(state + _GOLDEN)
    z = state
    z = uint64((z ^ (z >> uint64(30))) * _M1)
    z = uint64((z ^ (z >> uint64(27))) * _M2)
    return state, uint64(z ^ (z >> uint64(31)))


@kernel
def uniform_fill(state: np.uint64, lo: FloatArray, hi: FloatArray, out: FloatArray) -> np.uint64:
    """Fill ``out`` with independent uniform draws in [lo_i, hi_i); returns the new state."""
    for i in range(out.shape[0]):
        state, bits = splitmix64(state)
        u = float(bits >> uint64(11)) * (1.0 / 9007199254740992.0)  # 53 bits -> [0, 1)
        out[i] = lo[i] + u * (hi[i] - lo[i])
    return state


@kernel
def mix_values(state: np.uint64, values: FloatArray) -> np.uint64:
    """Fold the exact bits of every entry of the 1-D ``values`` into a SplitMix64 state.

    Used to derive a call's restart stream from its seed *and* its own data (target, start),
    so results stay reproducible while a retry from another start explores other restarts.
    """
    state = uint64(state)
    for i in range(values.shape[0]):
        state, bits = splitmix64(uint64(state ^ float_bits(values[i])))
        state = bits
    return state
