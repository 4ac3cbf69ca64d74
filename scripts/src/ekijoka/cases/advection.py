"""Periodic blockMesh boxes for culAdvectionFoam: write a case, run it (serial or
parallel), read back the final T and the per-step norms.

A case has 1, 2 or 3 solved directions (len(cells)); the others are one cell thick and
empty. Every solved direction is periodic (cyclic), so an exact solution after a whole
number of periods is the initial field."""
import os
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError
from ..readers.foam import read_internal_field, time_dirs
from .foamfile import foam_file, write_field

AXES = "xyz"
# blockMesh hex (0 1 2 3 4 5 6 7): the two faces normal to x, y and z
FACES = {"x": ([0, 4, 7, 3], [1, 2, 6, 5]), "y": ([0, 1, 5, 4], [3, 7, 6, 2]), "z": ([0, 3, 2, 1], [4, 5, 6, 7])}


@dataclass
class AdvectionCase:
    """A periodic box [0, size]^d with a uniform velocity, advected by culAdvectionFoam."""

    root: Path
    cells: tuple = (32,)
    size: tuple = None  # default: 1 in each solved direction
    velocity: tuple = (1.0, 0.0, 0.0)
    delta_t: float = 0.01
    steps: int = 1
    scheme: str = "Gauss CUL"
    splitting: bool = True
    integration: str = "Euler"
    decomposition: tuple = (2, 1, 1)
    write_precision: int = 17

    @property
    def dims(self) -> int:
        return len(self.cells)

    @property
    def n_cells(self) -> int:
        return int(np.prod(self.cells))

    def _size(self):
        size = tuple(self.size) if self.size else (1.0,) * self.dims
        return size + (1.0,) * (3 - self.dims)

    def spacing(self):
        n = tuple(self.cells) + (1,) * (3 - self.dims)
        return tuple(L / k for L, k in zip(self._size(), n))

    def centres(self):
        """Cell centres (x, y, z), each of shape (n_cells,), in blockMesh order (x fastest)."""
        n = tuple(self.cells) + (1,) * (3 - self.dims)
        axes = [(np.arange(k) + 0.5) * h for k, h in zip(n, self.spacing())]
        z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
        return x.ravel(), y.ravel(), z.ravel()

    def write(self, T0):
        """Write the case with initial cell values T0 (array of n_cells)."""
        r = Path(self.root)
        if r.exists():
            shutil.rmtree(r)
        T0 = np.asarray(T0, dtype=float)
        if T0.size != self.n_cells:
            raise EkijokaError(f"{r}: T0 has {T0.size} values for {self.n_cells} cells")
        L = self._size()
        n = tuple(self.cells) + (1,) * (3 - self.dims)
        verts = [(0, 0, 0), (L[0], 0, 0), (L[0], L[1], 0), (0, L[1], 0),
                 (0, 0, L[2]), (L[0], 0, L[2]), (L[0], L[1], L[2]), (0, L[1], L[2])]
        patches, types = [], {}
        for d, axis in enumerate(AXES):
            lo, hi = FACES[axis]
            if d < self.dims:
                patches.append((f"{axis}0", {"type": "cyclic", "neighbourPatch": f"{axis}1", "faces": [lo]}))
                patches.append((f"{axis}1", {"type": "cyclic", "neighbourPatch": f"{axis}0", "faces": [hi]}))
                types[f"{axis}0"] = types[f"{axis}1"] = "cyclic"
            else:
                patches.append((f"{axis}Empty", {"type": "empty", "faces": [lo, hi]}))
                types[f"{axis}Empty"] = "empty"
        foam_file(r / "system/blockMeshDict", {
            "scale": 1, "vertices": [[float(c) for c in v] for v in verts],
            "blocks": ["hex", list(range(8)), list(n), "simpleGrading", [1, 1, 1]], "boundary": patches})
        foam_file(r / "system/controlDict", {
            "application": "culAdvectionFoam", "libs": ['"libculSchemes.so"'],
            "startFrom": "startTime", "startTime": 0, "stopAt": "endTime", "endTime": self.steps * self.delta_t,
            "deltaT": self.delta_t, "writeControl": "timeStep", "writeInterval": self.steps, "purgeWrite": 0,
            "writeFormat": "ascii", "writePrecision": self.write_precision, "writeCompression": False,
            "timeFormat": "general", "timePrecision": 12, "runTimeModifiable": False})
        foam_file(r / "system/fvSchemes", {
            "ddtSchemes": {"default": "Euler"}, "gradSchemes": {"default": ("Gauss", "linear")},
            "divSchemes": {"default": "none", "div(phi,T)": tuple(self.scheme.split())},
            "laplacianSchemes": {"default": ("Gauss", "linear", "corrected")},
            "interpolationSchemes": {"default": "linear"}, "snGradSchemes": {"default": "corrected"}})
        foam_file(r / "system/fvSolution", {
            "solvers": {}, "advection": {"directionalSplitting": self.splitting, "timeIntegration": self.integration}})
        px, py, pz = self.decomposition
        foam_file(r / "system/decomposeParDict",
                  {"numberOfSubdomains": px * py * pz, "method": "simple", "coeffs": {"n": [px, py, pz]}})
        bf = {p: {"type": t} for p, t in types.items()}
        write_field(r / "0/T", "volScalarField", [0, 0, 0, 0, 0, 0, 0], T0, bf)
        write_field(r / "0/U", "volVectorField", [0, 1, -1, 0, 0, 0, 0], self.velocity, bf)
        return self

    def run(self, env=None, nprocs=1, timeout=900):
        """blockMesh (decomposePar), culAdvectionFoam, (reconstructPar).
        Returns the wall time of the solver's time loop [s]."""
        env = dict(os.environ if env is None else env)
        if shutil.which("culAdvectionFoam", path=env.get("PATH")) is None:
            raise EkijokaError("culAdvectionFoam: not found on PATH; fix: run ./Allrun test"
                               " (it builds it) and source build/bashrc")
        self._run(["blockMesh"], env, timeout)
        if nprocs > 1:
            self._run(["decomposePar", "-force"], env, timeout)
            log = self._run(["mpirun", "-np", str(nprocs), "culAdvectionFoam", "-parallel"], env, timeout)
            self._run(["reconstructPar", "-latestTime"], env, timeout)
        else:
            log = self._run(["culAdvectionFoam"], env, timeout)
        (Path(self.root) / "log.culAdvectionFoam").write_text(log)
        m = re.search(r"time loop wall time (\S+) s", log)
        if not m:
            raise EkijokaError(f"{self.root}: culAdvectionFoam did not report its wall time")
        return float(m.group(1))

    def _run(self, cmd, env, timeout):
        proc = subprocess.run(cmd, cwd=self.root, env=env, capture_output=True, text=True, timeout=timeout)
        if proc.returncode != 0:
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-30:])
            raise EkijokaError(f"{self.root}: {' '.join(cmd)} failed ({proc.returncode}):\n{tail}")
        return proc.stdout + proc.stderr

    def result(self) -> np.ndarray:
        """T at the last time written (reconstructed after a parallel run)."""
        last = time_dirs(self.root)[-1][1]
        return read_internal_field(last / "T", self.n_cells)

    def norms(self) -> dict:
        """postProcessing/advection.dat as arrays: time, min, max, L2, integral (one row per step,
        the first the initial field)."""
        path = Path(self.root) / "postProcessing" / "advection.dat"
        if not path.is_file():
            raise EkijokaError(f"{path}: not found; did culAdvectionFoam run?")
        data = np.loadtxt(path, ndmin=2)
        return dict(zip(("time", "min", "max", "L2", "integral"), data.T))
