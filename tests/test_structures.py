"""What stands on the liquefaction bed (issue 13, item 3): rigid structures of overlapping
spheres (LIGGGHTS fix rigid, `ekijoka structures`) on the small bed of
tests/test_liquefaction.py.

The IB gives each sphere of a body the buoyancy of its own disk; the disks of one body
overlap, so their sum exceeds what the body displaces, and DEM/bodies.in takes the excess
back. A body as heavy as the water it displaces then stays where it is, which also shows
that fix rigid sums the coupling's per-atom loads (couple/cfd/force's post_force lands
before fix rigid's final_integrate)."""
import numpy as np

from ekijoka.analysis.structures import measure_structures, read_info
from ekijoka.readers.particles import read_particles

from test_liquefaction import small_bed

RHO, G = 1000.0, 9.81


def pipe(sg, centre, diameter=0.008):
    return f"""FoamFile {{ version 2.0; format ascii; class dictionary; object structureProperties; }}
pipe
{{
    type            pipe;
    centre          ({centre[0]} {centre[1]});
    diameter        {diameter};
    sphereRadius    0.001;
    spacing         0.0008;
    specificGravity {sg};
}}
"""


def test_neutral_body_in_still_water_keeps_its_place(tmp_path, foam_env):
    """A filled disk of 37 spheres (8 mm, its fluid disks 1.3 x its union) as heavy as the
    water it displaces, free in the still water above a small bed, 0.1 s: the fluid's
    vertical load on its spheres (postProcessing/particles.csv) is the buoyancy of its
    disks, rho g N pi (c R)^2 t, to 3 % (measured 1.00x), 1.3 x rho g V_f; with the deck's
    correction the body stays put (its centre moves under 2 % of what the uncorrected
    excess would have moved it, free, by 0.1 s)."""
    run = small_bed(tmp_path, foam_env, end_time=0.1, height=0.05, level=0.045, write_interval=320,
                    structures=pipe(1.0, (0.02, 0.034)))
    info = read_info(run)[0]
    lo, hi = info["ids"]
    n = hi - lo + 1
    hist = read_particles(run / "postProcessing/particles.csv")
    t_last = hist.times[-1]
    p = hist.at(t_last)
    body = (p["id"] >= lo) & (p["id"] <= hi)
    fy = p["fy"][body].sum()
    b_disks, b_true = RHO * G * info["disk_volume"], RHO * G * info["fluid_volume"]
    print(f"{n} spheres: fluid load {fy:.4e} N at {t_last} s, rho g V_disks {b_disks:.4e}, "
          f"rho g V_f {b_true:.4e} (ratio {b_disks / b_true:.3f})")
    assert body.sum() == n
    assert abs(fy / b_disks - 1) < 0.03
    assert b_disks / b_true > 1.2
    rec = measure_structures(run)[0]
    # free, the excess would lift the body at (B_disks - B_f) / (m + m_V) (its mass and the
    # virtual mass LIGGGHTS integrates, C_V rho per sphere volume)
    m_v = RHO * n * 4 / 3 * np.pi * info["radius"] ** 3
    free = 0.5 * (b_disks - b_true) / (info["mass"] + m_v) * rec.t[-1] ** 2
    print(f"centre moved {abs(rec.rise).max() * 1e6:.2f} um (uncorrected, free: {free * 1e6:.0f} um), "
          f"rotated {np.degrees(np.abs(rec.angle).max()):.3f} deg")
    assert abs(rec.rise).max() < 0.02 * free
