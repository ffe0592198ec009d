"""The decorator of every compiled kinopt kernel, and the process's record of compiling.

``@kernel`` (or ``@kernel(inline="always")`` and the like, with ``numba.njit``'s options)
is ``njit(cache=True)`` with a cache that never stops a run: where Numba's on-disk cache
cannot be read (a truncated or foreign index) or written (a read-only install, a full disk,
an index Numba cannot pickle), one line on stderr says so and the run goes on, compiling the
kernel in memory; an unreadable index is discarded, so the next save starts a fresh one.

Compiled once per machine, where it can be: a signature that holds a function (a compiled
callback passed as an argument, alone or in a tuple) is never cached, since a dispatcher's
Numba type carries its memory address: such a key never matches in a new process, and every
process would append another entry to the index until Numba fails to write it. Generic
optimizers called with a caller's function (:func:`kinopt.optimize.bfgs.bfgs`,
:func:`~kinopt.optimize.lm.levenberg_marquardt`, the entries of
:func:`kinopt.optimize.sqp.sqp_entry` and :func:`kinopt.optimize.ipm.ipm_entry`) are
therefore compiled once per process and function; kinopt's own callbacks reach their
optimizers through cached module-level entries that name them as globals (``motion_bfgs``,
``chain_path_solve``, ``motion_sqp``).
An entry that hands such a global on to a kernel that is not inlined wraps it in
:func:`kinopt._intrinsics.static` (else Numba passes the function's Python object by its
address, and the entry's machine code cannot be cached).

Budgets measure solving, not compiling: :func:`solve_clock` is ``time.perf_counter`` less
the seconds this process spent loading or compiling kernels (the time Numba's compiler
lock was held or waited for), so a wall-clock budget read with it does not run out while a
first call compiles. The first compile of a cached kinopt kernel in a process says so on
stderr, once.
"""

from __future__ import annotations

import contextlib
import sys
import threading
import time
import weakref
from collections.abc import Callable
from typing import Any, TypeVar, overload

from numba import njit, types
from numba.core import event
from numba.core.caching import FunctionCache

__all__ = [
    "KernelCache",
    "compile_seconds",
    "entry_point",
    "holds_function",
    "kernel",
    "quiet_compiling",
    "say",
    "solve_clock",
]

F = TypeVar("F", bound=Callable[..., Any])

# The kernels made by @kernel whose machine code goes to the on-disk cache.
_cached: weakref.WeakSet[Any] = weakref.WeakSet()


_said: set[str] = set()


def say(line: str, once: str | None = None) -> None:
    """One line on stderr (the only output of the library outside the CLI); with ``once``,
    only the first line of that key in this process."""
    if once is not None:
        if once in _said:
            return
        _said.add(once)
    print(f"kinopt: {line}", file=sys.stderr, flush=True)


def holds_function(sig: Any) -> bool:
    """True if a signature (a tuple of Numba types, or a ``Signature``) has a function among
    its arguments, directly or inside a tuple: one the cache must not keep (module text)."""
    stack = list(getattr(sig, "args", sig))
    while stack:
        ty = stack.pop()
        if isinstance(ty, types.Dispatcher):
            return True
        if isinstance(ty, types.BaseTuple):
            stack.extend(getattr(ty, "types", ()))  # (a tuple's member types)
    return False


class KernelCache(FunctionCache):
    """Numba's function cache, which keeps no signature that holds a function and reports
    a cache it cannot read or write instead of raising (module text)."""

    def load_overload(self, sig: Any, target_context: Any) -> Any:
        if holds_function(sig):
            return None
        try:
            return super().load_overload(sig, target_context)
        except Exception as exc:
            say(f"the compiled-kernel cache of {self._py_func.__qualname__} could not be read "
                 f"({type(exc).__name__}: {exc}); compiling it again")  # fmt: skip
            with contextlib.suppress(Exception):  # (the save reports an unwritable cache)
                self.flush()  # an empty index in place of the unreadable one
            return None

    def save_overload(self, sig: Any, data: Any) -> None:
        if holds_function(sig):
            return
        try:
            super().save_overload(sig, data)
        except Exception as exc:
            say(f"the compiled-kernel cache in {self.cache_path} could not be written "
                 f"({type(exc).__name__}: {exc}); kernels stay compiled in memory, and the "
                 "next process compiles them again", once=f"save {self.cache_path}")  # fmt: skip


def _cache_for(dispatcher: Any) -> None:
    """Give ``dispatcher`` a :class:`KernelCache` (what ``Dispatcher.enable_caching`` does
    with Numba's own class); a function with no writable cache place stays uncached."""
    try:
        dispatcher._cache = KernelCache(dispatcher.py_func)
    except RuntimeError as exc:  # Numba found no folder it may write the cache to
        say(f"{dispatcher.py_func.__qualname__} is compiled without a cache ({exc})")
        return
    _cached.add(dispatcher)


@overload
def kernel(func: F) -> F: ...
@overload
def kernel(**options: Any) -> Callable[[F], F]: ...
def kernel(func: Any = None, **options: Any) -> Any:
    """``func`` compiled by ``numba.njit(**options)`` with a :class:`KernelCache`, or the
    decorator that compiles so where ``func`` is not given."""
    if "cache" in options:
        raise TypeError("kernel() always caches; give njit's other options")

    def make(f: Any) -> Any:
        dispatcher = njit(**options)(f)
        _cache_for(dispatcher)
        return dispatcher

    return make if func is None else make(func)


class _CompilerTime(event.Listener):
    """Seconds during which some thread held or waited for Numba's compiler lock (loads from
    the cache and compiles), counted once where acquisitions nest or overlap."""

    def __init__(self) -> None:
        self.seconds = 0.0
        self._depth = 0
        self._since = 0.0
        self._lock = threading.Lock()

    def on_start(self, ev: event.Event) -> None:
        with self._lock:
            if self._depth == 0:
                self._since = time.perf_counter()
            self._depth += 1

    def on_end(self, ev: event.Event) -> None:
        with self._lock:
            if self._depth == 1:  # (seconds first: a reader that sees depth 0 sees them)
                self.seconds += time.perf_counter() - self._since
            self._depth -= 1


class _FirstCompile(event.Listener):
    """Says on stderr, once a process, that cached kinopt kernels are being compiled (not
    for a signature that holds a caller's function: that one compiles in every process)."""

    def __init__(self) -> None:
        self.said = False

    def on_start(self, ev: event.Event) -> None:
        if (not self.said and ev.data["dispatcher"] in _cached
                and not holds_function(ev.data["args"])):  # (compiled every process)
            self.said = True
            say("compiling solver kernels for this machine (done once: later runs load them "
                 "from Numba's cache)")

    def on_end(self, ev: event.Event) -> None:
        pass


_compiler_time = _CompilerTime()
_first_compile = _FirstCompile()
event.register("numba:compiler_lock", _compiler_time)
event.register("numba:compile", _first_compile)


def quiet_compiling() -> None:
    """This process no longer says that it compiles (a :mod:`kinopt.warmup` worker, whose
    caller reports for it)."""
    _first_compile.said = True


def _compile_seconds(now: float) -> float:
    """:func:`compile_seconds` with the clock's reading ``now`` (time.perf_counter)."""
    with _compiler_time._lock:
        total = _compiler_time.seconds
        if _compiler_time._depth > 0:
            total += now - _compiler_time._since
    return total


def compile_seconds() -> float:
    """Seconds this process has spent loading or compiling kernels so far."""
    return _compile_seconds(time.perf_counter())


def solve_clock() -> float:
    """A clock [s] that stands still while kernels load or compile: ``time.perf_counter()``
    less :func:`compile_seconds`. Budgets of Python-level searches and every result's
    ``time`` are read with it. Outside a compile it takes no lock (~0.1 us: it is read twice
    a solve): the compiler's seconds are settled before its depth returns to 0."""
    now = time.perf_counter()
    if _compiler_time._depth == 0:
        return now - _compiler_time.seconds
    return now - _compile_seconds(now)


def entry_point(kernel: Any, args: tuple[Any, ...]) -> Any:
    """The compiled entry point of ``kernel`` for these (already compiled) argument types.

    Numba's dispatcher computes the type of every argument on every call (about 3 us for
    records); the overload's entry point takes the same arguments without that. The caller
    must keep passing arguments of the same types (IKSolver does: it converts them itself).
    Falls back to the dispatcher if this Numba does not expose the entry point.
    """
    try:
        sig = tuple(kernel.typeof_pyval(a) for a in args)
        return kernel.overloads[sig].entry_point
    except (AttributeError, KeyError):  # pragma: no cover - other Numba versions
        return kernel
