"""The Martin & Moyce (1952) dam break (openfoam-cases/damBreakWaterAir): set a clone up
for a mesh and a volume-fraction method, run it, and read what it measured: the surge
front, the water volume, the bounds of alpha and the wall time."""
import csv
import re
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from foamlib import FoamFile

from ..cases.box import run
from ..cases.clone import clone_case
from .._errors import EkijokaError
from ..cases.methods import PRESETS
from ..readers.reference import reference_file

A = 0.05715  # [m] column width a = 2.25 in (the case's blockMesh scale)
G = 9.81
T_SCALE = np.sqrt(2 * G / A)  # T = t sqrt(2g/a)
REFERENCE = "MartinMoyce1952_surge_front_n2eq2_a2p25in_PySPH.csv"

# Volume-fraction methods: the fvSolution entries that select them in interIbDemFoam. MULES
# is interFoam's own alpha step (no `method`: the solver is interFoam step for step); the
# others are the vofAdvection library's. bounded: alpha stays in [0, 1]; conservative: the
# water volume is kept.
def _method(name, **kw):
    sol = {"solvers/alpha.water.*/method": name} if name != "MULES" else {}
    return dict(solver="interIbDemFoam", fvSolution=sol, bounded=True, conservative=True, **kw)


METHODS = {name: _method(name) for name in ("MULES", "isoAdvector", "CUL", "CULtangent")}
# the seed's method as a whole (ekijoka.cases.methods): CULtangent and the explicit CUL velocity step
METHODS["seed"] = dict(METHODS["CULtangent"], fvSolution=PRESETS["seed"]["system/fvSolution"],
                       fvSchemes=PRESETS["seed"]["system/fvSchemes"])


def reference():
    """(T, Z) of the experiment (n^2 = 2, a = 2.25 in) from the reference folder
    (ekijoka.readers.reference: $EKIJOKA_REFERENCE or ../shared/reference), or None with a
    one-line note when it is missing."""
    path = reference_file(REFERENCE)
    if path is None:
        return None
    rows = [l.split(",") for l in path.read_text().splitlines()
            if l.strip() and not l.startswith("#") and l[0] not in "TZ"]
    return np.array(rows, dtype=float)


@dataclass
class DamBreakRun:
    root: Path
    n: int
    method: str
    wall: float = float("nan")
    log: str = ""
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        self.root = Path(self.root)

    # --- set-up -------------------------------------------------------------------
    @classmethod
    def create(cls, dest, n, method, end_time=0.5, env=None, fv_solution=None, fv_schemes=None,
               max_co=0.5, max_delta_t=1e-3):
        """Clone the case to dest with n cells per column width a and the given method.
        fv_solution / fv_schemes: {entry: value} set with foamDictionary (e.g.
        {"PIMPLE/densitySmoothing": "2"})."""
        if method not in METHODS:
            raise EkijokaError(f"{method}: unknown volume-fraction method; fix: use one of "
                               f"{', '.join(METHODS)}")
        root = clone_case("damBreakWaterAir", dest)
        self = cls(root, n, method)
        # the mesh with foamlib, which sets nx and ny where they are (foamDictionary
        # would expand $nx in blocks before setting it)
        with FoamFile(root / "system/blockMeshDict") as mesh:
            mesh["nx"], mesh["ny"] = 15 * n, 3 * n
        sets = {("system/controlDict", "endTime"): repr(end_time),
                ("system/controlDict", "maxCo"): repr(max_co),
                ("system/controlDict", "maxAlphaCo"): repr(max_co),
                ("system/controlDict", "maxDeltaT"): repr(max_delta_t),
                ("system/controlDict", "application"): METHODS[method]["solver"],
                # the CUL face schemes, for a fvSchemes entry like div(rhoPhi,U) Gauss CUL
                ("system/controlDict", "libs"): '("libculSchemes.so")'}
        for entry, value in {**METHODS[method].get("fvSolution", {}), **(fv_solution or {})}.items():
            sets[("system/fvSolution", entry)] = value
        for entry, value in {**METHODS[method].get("fvSchemes", {}), **(fv_schemes or {})}.items():
            sets[("system/fvSchemes", entry)] = value
        for (dict_file, entry), value in sets.items():
            run(["foamDictionary", "-entry", entry, "-set", value, dict_file], root, env)
        return self

    def run(self, env):
        """blockMesh, setFields, the solver (1 rank); the wall time is the solver's own."""
        if (self.root / "0").exists():
            shutil.rmtree(self.root / "0")
        shutil.copytree(self.root / "0.orig", self.root / "0")
        mesh = run(["blockMesh"], self.root, env).stdout
        cells = int(re.search(r"nCells: (\d+)", mesh).group(1))
        if self.n and cells != 45 * self.n ** 2:
            raise EkijokaError(f"{self.root}/system/blockMeshDict: {cells} cells, expected {45 * self.n ** 2}")
        run(["setFields"], self.root, env)
        start = time.perf_counter()
        proc = run([METHODS[self.method]["solver"]], self.root, env, check=False, timeout=3600)
        self.wall = time.perf_counter() - start
        self.log = proc.stdout + proc.stderr
        (self.root / f"log.{METHODS[self.method]['solver']}").write_text(self.log)
        (self.root / "wall_time").write_text(f"{self.wall}\n")
        self.returncode = proc.returncode
        return self

    @classmethod
    def read(cls, root, n, method):
        """A finished run, read back (its log, return code 0, wall time)."""
        self = cls(root, n, method)
        self.log = (self.root / f"log.{METHODS[method]['solver']}").read_text()
        wall = self.root / "wall_time"
        if wall.is_file():
            self.wall = float(wall.read_text())
        else:  # an earlier bench-dambreak kept it only in its table
            table = self.root.parent.parent / "dambreak.csv"
            with table.open() as f:
                self.wall = next(float(row["wall_s"]) for row in csv.DictReader(f)
                                 if row["method"] == method and int(row["cells_per_a"]) == n)
        self.returncode = 0
        return self

    # --- results ------------------------------------------------------------------
    def front(self):
        """(t, x_front): the last 0.5 crossing of alpha along the bottom cell row, linearly
        interpolated between cell centres, at every sampling time."""
        out = []
        base = self.root / "postProcessing" / "front"
        for d in sorted(base.iterdir(), key=lambda p: float(p.name)) if base.is_dir() else []:
            data = np.loadtxt(next(d.glob("bottom_alpha*.xy")))
            x, a = data[:, 0], data[:, 1]
            wet = np.nonzero(a >= 0.5)[0]
            if wet.size == 0:
                continue
            i = wet[-1]
            if i + 1 < len(x):
                xf = x[i] + (a[i] - 0.5) / (a[i] - a[i + 1]) * (x[i + 1] - x[i])
            else:
                xf = x[i]
            out.append((float(d.name), xf))
        return np.array(out).reshape(-1, 2)

    def front_error(self, ref=None):
        """Z_sim - Z_exp at the measured T (those the run reached): (T, Z_exp, Z_sim);
        no rows without the reference curve."""
        ref = reference() if ref is None else ref
        if ref is None:
            return np.empty((0, 3))
        tf = self.front()
        T, Z = tf[:, 0] * T_SCALE, tf[:, 1] / A
        keep = ref[:, 0] <= T[-1] if len(T) else ref[:, 0] < 0
        return np.column_stack([ref[keep, 0], ref[keep, 1], np.interp(ref[keep, 0], T, Z)])

    def volume(self):
        """(t, water volume [m^3]) every step."""
        return _table(self.root / "postProcessing/waterVolume/0/volFieldValue.dat")[:, :2]

    def alpha_bounds(self):
        """(t, min alpha, max alpha) every step."""
        path = self.root / "postProcessing/alphaBounds/0/fieldMinMax.dat"
        rows = []
        for line in path.read_text().splitlines():
            if line.startswith("#") or not line.strip():
                continue
            nums = re.sub(r"\([^)]*\)", " ", line).split()
            # Time, field, min, [proc,] max, [proc]
            vals = [v for v in nums[2:] if _isnum(v)]
            rows.append((float(nums[0]), float(vals[0]), float(vals[-2 if len(vals) > 2 else -1])))
        return np.array(rows)

    def end_time(self):
        times = re.findall(r"^Time = (\S+)", self.log, re.M)
        return float(times[-1]) if times else 0.0

    def steps(self):
        return len(re.findall(r"^Time = ", self.log, re.M))

    def max_courant(self):
        """The largest Courant number the log prints (that of the velocity after each step;
        maxCo sets the step from the one before), nan if none."""
        co = [float(c) for c in re.findall(r"^Courant Number mean: \S+ max: (\S+)", self.log, re.M)]
        return max(co) if co else float("nan")

    def cpu_time(self):
        """The solver's own CPU time (its last ExecutionTime), nan if it printed none: less
        sensitive to the other jobs on a shared machine than the wall time."""
        t = re.findall(r"^ExecutionTime = (\S+) s", self.log, re.M)
        return float(t[-1]) if t else float("nan")

    def pressure_iterations(self):
        """The linear solver's iterations on p_rgh over the run: most of a dam break's cost,
        and no noise."""
        return sum(int(n) for n in re.findall(r"Solving for p_rgh,.*No Iterations (\d+)", self.log))

    def has_nan(self):
        return bool(re.search(r"\bnan\b", self.log, re.I))


def _isnum(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


def _table(path):
    if not Path(path).is_file():
        raise EkijokaError(f"{path}: not found (did the run start?)")
    rows = [l.split() for l in Path(path).read_text().splitlines() if l.strip() and not l.startswith("#")]
    return np.array([[float(v) for v in r] for r in rows])
