"""Readers of what runs write: LIGGGHTS dumps (dump), OpenFOAM fields and dictionaries
(foam), particle output (particles), the reference folder (reference)."""
from .dump import DumpFrame, closest_approach, iter_dump, last_frame, read_dump
from .foam import read_internal_field, time_dirs
from .particles import ParticleHistory, read_particles, read_particles_vtk
from .reference import candidate_dir, reference_dir, reference_file, reference_note

__all__ = ["DumpFrame", "closest_approach", "iter_dump", "last_frame", "read_dump",
           "read_internal_field", "time_dirs", "ParticleHistory", "read_particles",
           "read_particles_vtk", "candidate_dir", "reference_dir", "reference_file", "reference_note"]
