"""Case builders: cases written in Python (box: a box of water with a LIGGGHTS deck;
vof, advection: the method benchmarks' squares and periodic boxes; hard: the stability
suite), clones of the shipped cases (clone), method presets (methods), and the one
writer of OpenFOAM files (foamfile, through foamlib)."""
from .advection import AdvectionCase
from .box import DECK_FOOTER, BoxCase, deck_header, error_lines, mpirun, run, run_solver
from .clone import clone_case, repo_root
from .foamfile import foam_file, write_field
from .methods import PRESETS, apply_preset, preset_entries
from .vof import BENCHMARKS, RIDER_KOTHE, ZALESAK, VofCase, area_fractions, interface_thickness

__all__ = ["AdvectionCase", "DECK_FOOTER", "BoxCase", "deck_header", "error_lines", "mpirun", "run",
           "run_solver", "clone_case", "repo_root", "foam_file", "write_field", "PRESETS", "apply_preset",
           "preset_entries", "BENCHMARKS", "RIDER_KOTHE", "ZALESAK", "VofCase", "area_fractions",
           "interface_thickness"]
