"""ekijoka structures CASE: the rigid structures of a liquefaction bed
(constant/structureProperties: a footing on the surface, a buried pipe) as LIGGGHTS
includes: DEM/structures.atoms and DEM/structures.settle (DEM/in.structures places
them), DEM/bodies.in (DEM/in.liggghts: the fix rigid bodies, and the IB's buoyancy
excess taken back) and DEM/structures.json (ekijoka liquefaction). Without
structureProperties DEM/bodies.in only names every atom a grain (the scene as it was).
Needs DEM/grains.in and, for a footing, DEM/bed.dump (the deposited bed)."""
from pathlib import Path

from ..cases import structures as _structures


def add_parser(sub):
    p = sub.add_parser("structures", help="a liquefaction bed's footing and pipe as LIGGGHTS rigid bodies")
    p.add_argument("case_dir")


def run(args):
    case = Path(args.case_dir)
    found = _structures.read_structures(case)
    _structures.write_decks(case, found)
    for s in found:
        what = (f"bearing pressure {s.keys['bearingPressure']} Pa" if s.kind == "footing"
                else f"specific gravity {s.keys['specificGravity']}")
        print(f"ekijoka: structures: {s.name} ({s.kind}, {what}): {len(s.x)} spheres of R {s.radius * 1e3:g} mm, "
              f"density {s.density:.5g} kg/m^3, mass {s.mass:.4g} kg, V_f {s.fluid_volume:.4g} m^3 (its IB disks "
              f"{s.disk_volume / s.fluid_volume:.3f} x that), centre ({s.x.mean():.4f}, {s.y.mean():.4f}) m")
    if not found:
        print(f"ekijoka: structures: none ({case / _structures.STRUCTURE_FILE} absent)")
