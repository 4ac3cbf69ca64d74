"""Unit-square 2-D cases for vofAdvectionFoam (prescribed velocity, one cell thick):
the initial shapes of the Zalesak and Rider-Kothe benchmarks as cell area fractions,
writing a case, running it, reading the final alpha and the per-step volume record."""
import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from foamlib import FoamFile

from .._errors import EkijokaError
from ..readers.foam import read_internal_field, time_dirs
from .foamfile import foam_file, write_field

METHODS = ("MULES", "isoAdvector", "CUL", "CULtangent")
# Keys for every method in one dictionary: each method reads its own (vofAdvection.H).
# MULES: explicit, one pass; nLimiterIter 10 because 3 (interFoam's usual) leaves
# undershoots of 1e-4 here, and a second pass (nAlphaCorr 2) without MULESCorr is unbounded
ALPHA_KEYS = ("nAlphaCorr 1; cAlpha 1; MULESCorr no; nLimiterIter 10; "
              "isoFaceTol 1e-8; surfCellTol 1e-8; nAlphaBounds 3; snapTol 1e-12; clip true;")


# --- shapes: indicator functions of (x, y) arrays -------------------------------------------

def disk(cx=0.5, cy=0.75, r=0.15):
    return lambda x, y: (x - cx) ** 2 + (y - cy) ** 2 <= r * r


def slotted_disk(cx=0.5, cy=0.75, r=0.15, width=0.05, top=0.85):
    """Zalesak's disk scaled to the unit square: slot of the given width from the bottom
    of the disk up to y = top."""
    inside = disk(cx, cy, r)
    return lambda x, y: inside(x, y) & ~((np.abs(x - cx) <= width / 2) & (y <= top))


def slotted_disk_perimeter(r=0.15, width=0.05, top=0.85, cy=0.75):
    y_cut = cy - np.sqrt(r * r - (width / 2) ** 2)  # where the slot walls meet the circle
    return r * (2 * np.pi - 2 * np.arcsin(width / (2 * r))) + 2 * (top - y_cut) + width


def area_fractions(shape, n, sub=16):
    """Cell area fractions of the shape on an n x n unit-square mesh (sub x sub samples
    per cell; blockMesh order, x fastest)."""
    h = 1.0 / n
    s = (np.arange(sub) + 0.5) / sub * h
    out = np.zeros((n, n))
    for j in range(n):  # one row of cells at a time keeps the memory small
        y = j * h + s
        x = (np.arange(n)[:, None] * h + s[None, :]).ravel()
        X, Y = np.meshgrid(x, y, indexing="xy")
        inside = shape(X, Y).reshape(sub, n, sub)
        out[j] = inside.mean(axis=(0, 2))
    return out.ravel()


@dataclass
class Benchmark:
    name: str
    shape: object
    perimeter: float
    velocity: str  # fvSolution prescribedVelocity body
    end_time: float
    max_speed: float  # largest |u| on the unit square (sets deltaT)
    write_times: tuple = ()


ZALESAK = Benchmark(
    "zalesak", slotted_disk(), slotted_disk_perimeter(),
    "type rotation; origin (0.5 0.5 0); omega %r; radius 0.5;" % (2 * np.pi), 1.0, np.pi)
RIDER_KOTHE = Benchmark(
    "riderKothe", disk(), 2 * np.pi * 0.15, "type singleVortex; period 8;", 8.0, 1.0, (4.0,))
BENCHMARKS = {b.name: b for b in (ZALESAK, RIDER_KOTHE)}


@dataclass
class VofCase:
    """A unit square n x n (one cell thick, z empty; or `layers` cells thick, a 3-D
    mesh with zero-gradient front and back), walls of type patch with zero-gradient
    alpha, advected by vofAdvectionFoam."""

    root: Path
    n: int = 32
    method: str = "CUL"
    velocity: str = ZALESAK.velocity
    delta_t: float = 1e-3
    steps: int = 10
    write_times: tuple = ()
    extra_keys: str = ""
    decomposition: tuple = (2, 1, 1)
    layers: int = 1

    @property
    def n_cells(self):
        return self.n * self.n * self.layers

    def write(self, alpha0):
        """alpha0: one value per cell of a layer (repeated in every layer)."""
        r = Path(self.root)
        if r.exists():
            shutil.rmtree(r)
        h = 1.0 / self.n
        z = h * self.layers
        foam_file(r / "system/blockMeshDict", {
            "scale": 1,
            "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, z], [1, 0, z], [1, 1, z], [0, 1, z]],
            "blocks": ["hex", list(range(8)), [self.n, self.n, self.layers], "simpleGrading", [1, 1, 1]],
            "boundary": [
                ("walls", {"type": "patch", "faces": [[0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2]]}),
                ("frontAndBack", {"type": "empty" if self.layers == 1 else "patch",
                                  "faces": [[0, 3, 2, 1], [4, 5, 6, 7]]})]})
        # Write at the requested times and at the end, each as a whole number of steps
        write_every = self.steps
        for t in self.write_times:
            k = round(t / self.delta_t)
            write_every = int(np.gcd(write_every, k)) if k else write_every
        foam_file(r / "system/controlDict", {
            "application": "vofAdvectionFoam", "startFrom": "startTime", "startTime": 0, "stopAt": "endTime",
            "endTime": self.steps * self.delta_t, "deltaT": self.delta_t, "writeControl": "timeStep",
            "writeInterval": write_every, "purgeWrite": 0, "writeFormat": "ascii", "writePrecision": 17,
            "writeCompression": False, "timeFormat": "general", "timePrecision": 12, "runTimeModifiable": False})
        foam_file(r / "system/fvSchemes", {
            "ddtSchemes": {"default": "Euler"}, "gradSchemes": {"default": ("Gauss", "linear")},
            "divSchemes": {"default": "none", "div(phi,alpha)": ("Gauss", "vanLeer"),
                           "div(phirb,alpha)": ("Gauss", "linear")},
            "laplacianSchemes": {"default": ("Gauss", "linear", "corrected")},
            "interpolationSchemes": {"default": "linear"}, "snGradSchemes": {"default": "corrected"}})
        # the method's entries and the velocity are OpenFOAM text (the benchmarks' and
        # the tests' way to give them): foamlib parses them
        alpha = {"method": self.method, "nAlphaSubCycles": 1, **FoamFile.loads(f"{ALPHA_KEYS} {self.extra_keys}")}
        foam_file(r / "system/fvSolution", {"solvers": {'"alpha.water.*"': alpha},
                                            "prescribedVelocity": dict(FoamFile.loads(self.velocity))})
        px, py, pz = self.decomposition
        foam_file(r / "system/decomposeParDict",
                  {"numberOfSubdomains": px * py * pz, "method": "simple", "coeffs": {"n": [px, py, pz]}})
        write_field(r / "0/alpha.water", "volScalarField", [0, 0, 0, 0, 0, 0, 0], np.tile(alpha0, self.layers),
                    {"walls": {"type": "zeroGradient"},
                     "frontAndBack": {"type": "empty" if self.layers == 1 else "zeroGradient"}})
        return self

    def run(self, env=None, nprocs=1, timeout=3600):
        """blockMesh (decomposePar), vofAdvectionFoam, (reconstructPar). Returns the wall
        time of the solver's time loop [s]."""
        env = dict(os.environ if env is None else env)
        if shutil.which("vofAdvectionFoam", path=env.get("PATH")) is None:
            raise EkijokaError("vofAdvectionFoam: not found on PATH; fix: run ./Allrun test"
                               " (it builds it) and source build/bashrc")
        self._run(["blockMesh"], env, timeout)
        if nprocs > 1:
            self._run(["decomposePar", "-force"], env, timeout)
            log = self._run(["mpirun", "-np", str(nprocs), "vofAdvectionFoam", "-parallel"], env, timeout)
            self._run(["reconstructPar"], env, timeout)
        else:
            log = self._run(["vofAdvectionFoam"], env, timeout)
        (Path(self.root) / "log.vofAdvectionFoam").write_text(log)
        m = re.search(r"time loop wall time (\S+) s", log)
        if not m:
            raise EkijokaError(f"{self.root}: vofAdvectionFoam did not report its wall time")
        return float(m.group(1))

    def _run(self, cmd, env, timeout):
        proc = subprocess.run(cmd, cwd=self.root, env=env, capture_output=True, text=True, timeout=timeout)
        if proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-30:])
            raise EkijokaError(f"{self.root}: {' '.join(cmd)} failed ({proc.returncode}):\n{tail}")
        return proc.stdout + proc.stderr

    def alpha(self, t=None) -> np.ndarray:
        """alpha.water at time t (default: the last written)."""
        dirs = time_dirs(self.root)
        path = dirs[-1][1] if t is None else min(dirs, key=lambda d: abs(d[0] - t))[1]
        return read_internal_field(path / "alpha.water", self.n_cells)

    def record(self) -> dict:
        """postProcessing/vof.dat: time, volume, min, max (one row per step, the first
        the initial field)."""
        path = Path(self.root) / "postProcessing" / "vof.dat"
        if not path.is_file():
            raise EkijokaError(f"{path}: not found; did vofAdvectionFoam run?")
        return dict(zip(("time", "volume", "min", "max"), np.loadtxt(path, ndmin=2).T))


def interface_thickness(alpha, n, perimeter, lo=0.01, hi=0.99):
    """Cells with lo < alpha < hi per cell of interface length: N h / P."""
    return np.count_nonzero((alpha > lo) & (alpha < hi)) * (1.0 / n) / perimeter
