"""A sphere held fixed in a uniform stream: drag coefficient against the standard
correlations (Schiller & Naumann 1933; Clift, Grace & Weber 1978, Bubbles, Drops and
Particles)."""
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile

from ..cases.box import BoxCase, deck_header, foam_file, run_solver
from ..readers.particles import read_particles

D, U_IN, RHO = 0.01, 0.1, 1000.0
# channel 12 d long, 6 d square, sphere 4 d from the inlet; slip side walls
LENGTH, WIDTH, X_SPHERE = 12 * D, 6 * D, 4 * D


def schiller_naumann(re):
    return 24 / re * (1 + 0.15 * re**0.687) if re <= 1000 else 0.44


def clift_grace_weber(re):
    w = np.log10(re)
    if re < 0.01:
        return 24 / re + 3 / 16
    if re <= 20:
        return 24 / re * (1 + 0.1315 * re ** (0.82 - 0.05 * w))
    if re <= 260:
        return 24 / re * (1 + 0.1935 * re**0.6305)
    return 10 ** (1.6435 - 1.1242 * w + 0.1558 * w**2)


def drag_case(root, re=10.0, res=6, end_time=None, nprocs=1):
    h = D / res
    nu = U_IN * D / re
    end_time = end_time or 15 * D / U_IN        # 15 convective times
    dt = 0.4 * h / U_IN
    # the held sphere touches nothing: contacts soft enough for the DEM step guard
    deck = (deck_header((0, 0, 0), (LENGTH, WIDTH, WIDTH), dt=dt / 10, gravity=(0, 0, -1), g=0.0,
                        kn=10.0, kt=2.5, gamman=0.01, gammat=0.005)
            + f"create_atoms 1 single {X_SPHERE} {WIDTH / 2} {WIDTH / 2} units box\n"
              f"set atom 1 diameter {D} density 2500\n"
              "fix cfd all couple/cfd couple_every 1 mpi\nfix cfd2 all couple/cfd/force transfer_density yes\n")
    case = BoxCase(Path(root), hi=(LENGTH, WIDTH, WIDTH), cells=(round(LENGTH / h), round(WIDTH / h), round(WIDTH / h)),
                   g=(0.0, 0.0, 0.0), deck=deck, delta_t=dt, end_time=end_time, write_interval=end_time / 5,
                   dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n',
                   pressure_solver="solver GAMG; smoother DIC; tolerance 1e-7; relTol 0.01;",
                   decomposition=(nprocs, 1, 1),
                   transport=f"water {{ transportModel Newtonian; nu {nu!r}; rho {RHO}; }}\n"
                             f"air {{ transportModel Newtonian; nu {nu!r}; rho {RHO}; }}").write()
    r = case.root
    FoamFile(r / "system/blockMeshDict")["boundary"] = [
        ("inlet", {"type": "patch", "faces": [[0, 4, 7, 3]]}),
        ("outlet", {"type": "patch", "faces": [[1, 2, 6, 5]]}),
        ("sides", {"type": "patch", "faces": [[0, 1, 5, 4], [3, 7, 6, 2], [0, 3, 2, 1], [4, 5, 6, 7]]})]
    foam_file(r / "0/U", f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform ({U_IN} 0 0);
boundaryField {{ inlet {{ type fixedValue; value uniform ({U_IN} 0 0); }}
  outlet {{ type zeroGradient; }} sides {{ type slip; }} }}
""", cls="volVectorField")
    foam_file(r / "0/p_rgh", """dimensions [1 -1 -2 0 0 0 0];
internalField uniform 0;
boundaryField { inlet { type zeroGradient; } outlet { type fixedValue; value uniform 0; } sides { type zeroGradient; } }
""", cls="volScalarField")
    foam_file(r / "0/alpha.water", """dimensions [0 0 0 0 0 0 0];
internalField uniform 1;
boundaryField { inlet { type fixedValue; value uniform 1; } outlet { type zeroGradient; } sides { type zeroGradient; } }
""", cls="volScalarField")
    with FoamFile(r / "system/fvSolution") as fv:     # the outlet fixes the pressure
        del fv["PIMPLE", "pRefCell"], fv["PIMPLE", "pRefValue"]
    return case


@dataclass
class DragResult:
    re: float
    res: float
    cd: float
    wall: float

    @property
    def error_sn(self):
        return self.cd / schiller_naumann(self.re) - 1


def run_drag(root, re, res, env, nprocs=1, end_time=None) -> DragResult:
    case = drag_case(root, re, res, end_time, nprocs)
    start = time.perf_counter()
    run_solver(case.root, env, nprocs=nprocs)
    wall = time.perf_counter() - start
    tr = read_particles(case.root / "postProcessing/particles.csv").trajectory(1)
    fx = tr["fx"][-1]
    cd = fx / (0.5 * RHO * U_IN**2 * np.pi * D**2 / 4)
    return DragResult(re, res, float(cd), wall)
