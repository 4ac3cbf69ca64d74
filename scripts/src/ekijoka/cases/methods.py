"""Numerical-method presets: the dictionary entries that switch a case between the
default method (what the shipped cases say: MULES, linearUpwind momentum in interFoam's
implicit equation) and the seed's (Moriguchi & Aoki: CUL advection with a sharp interface,
an explicit CUL step for the velocity). One place for both: `ekijoka method NAME CASE_DIR`
applies a preset, a case's Allrun does it for `-method NAME`, and the tests and benchmarks
read the same entries. The user guide's "Numerical-method presets" explains each entry."""
import subprocess
from pathlib import Path

from .._errors import EkijokaError

# {preset: {dictionary file: {entry: value}}}; the entries are foamDictionary -set paths
PRESETS = {
    # the shipped cases' own method: nothing to change
    "default": {},
    "seed": {
        "system/fvSolution": {
            # THINC on CUL's directional sweeps: conservative, bounded, 1-2 cells sharp
            "solvers/alpha.water.*/method": "CULtangent",
            # the velocity by one CUL step in sweeps, clipped (monotone semi-Lagrangian)
            "PIMPLE/momentumAdvection": "explicit",
            "PIMPLE/momentumBounds": "yes",
        },
        "system/fvSchemes": {
            "divSchemes/div(rhoPhi,U)": "Gauss CUL",
        },
        # the CUL face scheme's library (run-time selection of Gauss CUL)
        "system/controlDict": {"libs": '("libculSchemes.so")'},
    },
}


def preset_entries(name):
    """{(file, entry): value} of a preset; an unknown name is one error line."""
    if name not in PRESETS:
        raise EkijokaError(f"method preset '{name}': unknown; fix: use one of {' '.join(PRESETS)}")
    return {(f, e): v for f, entries in PRESETS[name].items() for e, v in entries.items()}


def apply_preset(name, case, env=None):
    """Set a preset's entries in the case folder with foamDictionary."""
    case = Path(case)
    for (dict_file, entry), value in preset_entries(name).items():
        if not (case / dict_file).is_file():
            raise EkijokaError(f"{case / dict_file}: missing; fix: run in a case folder (with system/)")
        proc = subprocess.run(["foamDictionary", "-entry", entry, "-set", value, dict_file], cwd=case, env=env,
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise EkijokaError(f"{case / dict_file}: foamDictionary -entry {entry} -set {value} failed: "
                               f"{(proc.stderr or proc.stdout).strip().splitlines()[-1:]}")
