"""Particle output of interIbDemFoam: postProcessing/particles.csv (one row per particle
and write time) and VTK/particles_<index>.vtk (legacy VTK, read with meshio)."""
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._errors import EkijokaError

COLUMNS = ("time id x y z vx vy vz wx wy wz fx fy fz tx ty tz radius density").split()


@dataclass
class ParticleHistory:
    """All rows of a particles.csv, as one numpy array per column."""

    columns: dict

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def ids(self):
        return np.unique(self.columns["id"]).astype(int)

    @property
    def times(self):
        return np.unique(self.columns["time"])

    def trajectory(self, pid: int) -> dict:
        """The rows of one particle, in time order."""
        rows = self.columns["id"] == pid
        if not rows.any():
            known = f"ids {self.ids.min()}-{self.ids.max()}" if len(self.ids) else "no particles"
            raise EkijokaError(f"particle {pid} is not in the output ({known})")
        order = np.argsort(self.columns["time"][rows], kind="stable")
        return {k: v[rows][order] for k, v in self.columns.items()}

    def at(self, time: float) -> dict:
        """The rows of every particle at the write time nearest to `time`, by id."""
        t = self.times[np.argmin(np.abs(self.times - time))]
        rows = self.columns["time"] == t
        order = np.argsort(self.columns["id"][rows])
        return {k: v[rows][order] for k, v in self.columns.items()}


def read_particles(path) -> ParticleHistory:
    """Read postProcessing/particles.csv."""
    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found; run the case first (it is written at write times)")
    with path.open() as f:
        header = f.readline().strip().split(",")
    if header != list(COLUMNS):
        raise EkijokaError(f"{path}:1: unexpected header {header}; expected {','.join(COLUMNS)}")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.size == 0:
        data = np.empty((0, len(COLUMNS)))
    return ParticleHistory({name: data[:, i] for i, name in enumerate(COLUMNS)})


def read_particles_vtk(path) -> dict:
    """Read one VTK/particles_<index>.vtk with meshio: points and point data by name."""
    import meshio

    path = Path(path)
    if not path.is_file():
        raise EkijokaError(f"{path}: not found")
    mesh = meshio.read(path)
    out = {"position": mesh.points}
    # meshio gives legacy-VTK scalars as (n, 1): make them (n,)
    out.update({k: v[:, 0] if v.ndim == 2 and v.shape[1] == 1 else v for k, v in mesh.point_data.items()})
    return out
