"""Ekijoka: read, prepare and plot interIbDemFoam runs.

Library use::

    import ekijoka
    run = ekijoka.read_particles("results/damBreakGrains/postProcessing/particles.csv")
    run.trajectory(1)["z"]
"""
from ._errors import EkijokaError
from .readers.particles import ParticleHistory, read_particles, read_particles_vtk
from .cases.clone import clone_case, repo_root

__all__ = [
    "EkijokaError",
    "ParticleHistory",
    "read_particles",
    "read_particles_vtk",
    "clone_case",
    "repo_root",
]
