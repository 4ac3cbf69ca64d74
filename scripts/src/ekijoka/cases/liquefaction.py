"""The liquefaction scene's set-up (openfoam-cases/liquefaction): its grains, rained from a
loose lattice, and its shaking (constant/shakingProperties -> the table of OpenFOAM's
tabulatedAccelerationSource). Conventions: y is up, x the shaking direction, z the 2D
scene's thickness."""
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError



# --- the grains ------------------------------------------------------------------------

def rain_lattice(n, width, spacing, seed, d_range, z, jitter=0.1):
    """n grains on a square lattice (spacing apart, rows from the floor up) filling the
    width, each shifted at random by up to jitter * (spacing - d_max) / 2 so that they
    settle into a disordered packing, diameters uniform in d_range. Returns x, y, d."""
    rng = np.random.default_rng(seed)
    d_lo, d_hi = d_range
    if spacing <= d_hi:
        raise EkijokaError(f"grains: spacing {spacing} must exceed the largest diameter {d_hi}")
    cols = int(width // spacing)
    rows = -(-n // cols)
    i, j = np.divmod(np.arange(n), cols)[1], np.divmod(np.arange(n), cols)[0]
    free = jitter * (spacing - d_hi) / 2
    x = (i + 0.5) * spacing + (width - cols * spacing) / 2 + rng.uniform(-free, free, n)
    y = (j + 0.5) * spacing + rng.uniform(-free, free, n)
    d = rng.uniform(d_lo, d_hi, n)
    assert rows == j.max() + 1
    return x, y, np.full(n, z), d


def floor_row(width, d_range, seed, z, gap=0.25):
    """A rough floor: one row of grains on the floor (y = r), across the width, diameters
    uniform in d_range, each a random gap of up to gap x d_min from the last. They are held
    where they are (the decks' group floor): a shaking table's base is glued sand, so that
    the bed shears within itself instead of sliding and rolling on a flat floor."""
    rng = np.random.default_rng(seed + 1)
    d_lo, d_hi = d_range
    x, d, edge = [], [], 0.0
    while True:
        di = rng.uniform(d_lo, d_hi)
        xi = edge + rng.uniform(0.0, gap * d_lo) + di / 2
        if xi + di / 2 > width:
            break
        x.append(xi)
        d.append(di)
        edge = xi + di / 2
    x, d = np.array(x), np.array(d)
    x += (width - edge) / 2            # half the room left at the right end moved to the left
    return x, d / 2, np.full(len(x), z), d


def write_grains(path, x, y, z, d, density, floor=0):
    """A LIGGGHTS include: one create_atoms and one set per grain (tags 1..n), then the
    group floor: the first `floor` tags, the grains of a rough floor held where they are
    (empty for a flat floor)."""
    lines = [f"# {len(x)} grains: d {d.min() * 1e3:.3f}-{d.max() * 1e3:.3f} mm, "
             f"{density:g} kg/m^3 (ekijoka grains)"
             + (f"; tags 1-{floor} are the rough floor, held" if floor else "")]
    for k, (xi, yi, zi, di) in enumerate(zip(x, y, z, d), start=1):
        lines.append(f"create_atoms 1 single {xi:.7f} {yi:.7f} {zi:.7f} units box")
        lines.append(f"set atom {k} diameter {di:.7f} density {density:g}")
    lines.append(floor_group(floor))
    Path(path).write_text("\n".join(lines) + "\n")


def floor_group(floor):
    """The LIGGGHTS group of a rough floor's grains (tags 1..floor; empty when none)."""
    return f"group floor id 1:{floor}" if floor else "group floor subtract all all"


def floor_grains(grains_file):
    """How many grains (tags 1..n) of DEM/grains.in make its rough floor (0: none)."""
    for line in Path(grains_file).read_text().splitlines():
        w = line.split()
        if w[:3] == ["group", "floor", "id"]:
            return int(w[3].split(":")[1])
    return 0


# --- the shaking ------------------------------------------------------------------------

@dataclass
class Shaking:
    """a(t) = A env(t) sin(2 pi f (t - start)) along direction: env ramps linearly from 0
    to 1 over the first rampCycles, stays 1, and back to 0 over the last ones."""
    amplitude: float
    frequency: float
    cycles: float
    ramp_cycles: float
    start: float
    direction: tuple

    @classmethod
    def read(cls, case):
        from foamlib import FoamFile

        path = Path(case) / "constant/shakingProperties"
        if not path.is_file():
            raise EkijokaError(f"{path}: not found; fix: write the shaking's amplitude, frequency, "
                               "cycles, rampCycles, start and direction there")
        d = FoamFile(path)
        keys = {"amplitude": "amplitude 1.5;", "frequency": "frequency 10;", "cycles": "cycles 10;",
                "rampCycles": "rampCycles 1;", "start": "start 0.2;", "direction": "direction (1 0 0);"}
        values = {}
        for k, example in keys.items():
            if k not in d:
                raise EkijokaError(f"{path}: {k}: missing required key; fix: add an entry like '{example}'")
            values[k] = d[k]
        unknown = set(d.keys()) - set(keys) - {"FoamFile"}
        if unknown:
            raise EkijokaError(f"{path}: {sorted(unknown)[0]}: unknown key; fix: valid keys are: {' '.join(keys)}")
        s = cls(float(values["amplitude"]), float(values["frequency"]), float(values["cycles"]),
                float(values["rampCycles"]), float(values["start"]), tuple(float(c) for c in values["direction"]))
        if s.frequency <= 0 or s.cycles <= 0 or s.ramp_cycles < 0 or 2 * s.ramp_cycles > s.cycles:
            raise EkijokaError(f"{path}: frequency, cycles, rampCycles: need f > 0, cycles > 0 and "
                               "0 <= 2 rampCycles <= cycles; fix: e.g. cycles 10; rampCycles 1;")
        n = np.linalg.norm(s.direction)
        if n == 0 or abs(s.direction[1]) > 1e-12 * n:
            raise EkijokaError(f"{path}: direction: must be horizontal and not zero; fix: direction (1 0 0);")
        s.direction = tuple(np.asarray(s.direction) / n)
        return s

    @property
    def end(self):
        return self.start + self.cycles / self.frequency

    def envelope(self, t):
        c = (np.asarray(t, float) - self.start) * self.frequency   # cycles since the start
        if self.ramp_cycles == 0:
            env = np.ones_like(c)
        else:
            env = np.minimum(np.minimum(c, self.cycles - c) / self.ramp_cycles, 1.0)
        return np.where((c >= 0) & (c <= self.cycles), np.clip(env, 0, 1), 0.0)

    def acceleration(self, t):
        """a(t) along the direction [m/s^2]."""
        t = np.asarray(t, float)
        return self.amplitude * self.envelope(t) * np.sin(2 * np.pi * self.frequency * (t - self.start))

    def table(self, end_time, per_cycle=64):
        """tabulatedAccelerationSource rows (t, a) from 0 past end_time: per_cycle rows per
        cycle while shaking (its spline then follows the sine to 1e-4 of A), the ends of
        the shaking, and two rows before and after it."""
        t = np.linspace(self.start, self.end, int(round(self.cycles * per_cycle)) + 1)
        # two rows of zeros a row apart on either side: the spline (four rows) then
        # stays at zero outside the shaking but for the one row next to it
        step = t[1] - t[0]
        before = [0.0, self.start / 2] if self.start > 2 * step else [0.0]
        before = [b for b in before if b < self.start - 2 * step] + [self.start - 2 * step, self.start - step]
        # past endTime by 1 %: the last step's time, a sum of steps, can round above it
        after = [self.end + step, self.end + 2 * step, self.end + 1 / self.frequency,
                 max(1.01 * end_time, self.end + 2 / self.frequency)]
        before = [b for b in before if b >= 0]
        times = np.unique(np.concatenate([before, t, after]))
        return times, self.acceleration(times)


def write_table(case, end_time=None):
    """constant/acceleration.dat from constant/shakingProperties, up to endTime."""
    from foamlib import FoamFile

    case = Path(case)
    s = Shaking.read(case)
    if end_time is None:
        end_time = float(FoamFile(case / "system/controlDict")["endTime"])
    times, a = s.table(end_time)
    ex, ey, ez = s.direction
    rows = "\n".join(f"({t:.9g} (({ai * ex:.9g} {ai * ey:.9g} {ai * ez:.9g}) (0 0 0) (0 0 0)))"
                     for t, ai in zip(times, a))
    out = case / "constant/acceleration.dat"
    out.write_text("// a(t) of the container (ekijoka shaking-table, from constant/shakingProperties):\n"
                   "// (t ((ax ay az) (Omega) (dOmega/dt)))\n(\n" + rows + "\n)\n")
    return out, s
