"""Geometric inverse kinematics by subproblem decomposition (Paden-Kahan subproblems as
generalized by IK-Geo, Elias & Wen 2022): every solution of a 6-joint arm whose axes
intersect or are parallel in the right places, in closed form or from one polynomial.

Each subproblem is a compiled kernel in its own module, with its derivation:
:mod:`~kinopt.analytic.sp1` (a rotation taking one point onto another),
:mod:`~kinopt.analytic.sp2` (two rotations about two axes to a common point),
:mod:`~kinopt.analytic.sp3` (a rotation to a distance), :mod:`~kinopt.analytic.sp4` (a
rotation to a plane), :mod:`~kinopt.analytic.sp6` (two angles from two equations of the
SP4 kind, the subproblem of three parallel axes), with :mod:`~kinopt.analytic.quartic`.

Conventions: vectors are 3-tuples of floats and rotations 9-tuples, row by row
(:mod:`~kinopt.analytic.vec3`: they stay in registers inside the compiled code), axes unit
vectors, and
:math:`R(k, \\theta)` the right-handed rotation by :math:`\\theta` about ``k``:

.. math:: R(k, \\theta)\\, p = k (k^T p) + \\cos\\theta\\,(p - k (k^T p))
          + \\sin\\theta\\,(k \\times p).
"""
