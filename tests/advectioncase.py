"""Helpers for the CUL tests: periodic boxes run by culAdvectionFoam (the case writer is
ekijoka.cases.advection, shared with `ekijoka bench-advection`)."""
import numpy as np

from ekijoka.cases import AdvectionCase

DT = 0.01  # every case uses this step; velocities are set from the wanted Courant number


def periodic_case(root, cells, courant, **kw):
    """A unit periodic box with velocity component d = courant[d] * dx_d / DT."""
    courant = tuple(courant) + (0.0,) * (3 - len(courant))
    spacing = [1.0 / n for n in cells] + [1.0] * (3 - len(cells))
    velocity = tuple(c * h / DT for c, h in zip(courant, spacing))
    return AdvectionCase(root, cells=tuple(cells), velocity=velocity, delta_t=DT, **kw)


def run_case(case, T0, env, nprocs=1):
    case.write(T0)
    case.run(env=env, nprocs=nprocs)
    return case


def lagrange_departure_update(f, courant):
    """Independent reference: one semi-Lagrangian step on a uniform periodic 1-D grid.
    The value at the departure point x_i - c dx is the cubic Lagrange interpolant through
    the four nodes around the departure interval [x_j, x_j+1] (j-1 .. j+2), built from the
    general Lagrange basis (no QUICKEST coefficients)."""
    n = f.size
    out = np.empty(n)
    for i in range(n):
        xd = i - courant  # departure point in units of dx, node k at k
        j = int(np.floor(xd + 1e-12))  # the interval [j, j+1] holding xd (xd = j at c = 1)
        nodes = np.arange(j - 1, j + 3)
        value = 0.0
        for a in nodes:
            basis = np.prod([(xd - b) / (a - b) for b in nodes if b != a])
            value += basis * f[a % n]
        out[i] = value
    return out
