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


def pipe(sg, centre, diameter=0.008, held=False):
    """constant/structureProperties with one filled disk (a pipe) of specific gravity sg."""
    return {"pipe": {"type": "pipe", "centre": list(centre), "diameter": diameter, "sphereRadius": 0.001,
                     "spacing": 0.0008, "specificGravity": sg, "held": held}}


def body_run(tmp_path, env, sg, held=False):
    """A filled disk of 45 spheres (8 mm outline) of specific gravity sg, free in the
    still water above a small bed (20 mm of water over 24 mm of grains), 0.1 s."""
    run = small_bed(tmp_path / f"sg{sg}{'held' if held else ''}", env, end_time=0.1, height=0.05, level=0.045,
                    write_interval=320, structures=pipe(sg, (0.02, 0.034), held=held))
    info = read_info(run)[0]
    hist = read_particles(run / "postProcessing/particles.csv")
    p = hist.at(hist.times[-1])
    body = (p["id"] >= info["ids"][0]) & (p["id"] <= info["ids"][1])
    assert body.sum() == info["ids"][1] - info["ids"][0] + 1
    return info, p["fy"][body].sum(), measure_structures(run)[0]


def test_body_buoyancy_and_fix_rigid_sums_the_coupling(tmp_path, foam_env):
    """The fluid's vertical load on a body's spheres (postProcessing/particles.csv, by
    0.09 s, as LIGGGHTS gets it: scaled by the 2D sphere-over-disk ratio s) is the
    buoyancy of its overlapping disks, s rho g N pi (c R)^2 t, to 3 % (measured 1.0002 x,
    the disks 2.0 x what the body displaces): the excess the deck takes back. Then a body
    of specific gravity 0.5 rises (fix rigid sums the upward per-atom loads; measured
    3.76 mm by 0.1 s), while one as heavy as the water it displaces stays: under 5 % of
    the light one's rise (measured -0.024 mm, 0.6 %; before the deck took the excess
    back in LIGGGHTS's world it rose 1.1 mm, and the whole excess, twice the light
    body's net lift, would raise it faster than the light one). Its rotation stays under
    0.2 degrees (measured 0.004)."""
    neutral, fy, still = body_run(tmp_path, foam_env, 1.0)
    # LIGGGHTS's world: the coupling scales a disk's load by s = 4R / (3 t c^2)
    s2d = neutral["scale"]
    b_disks, b_true = s2d * RHO * G * neutral["disk_volume"], s2d * RHO * G * neutral["fluid_volume"]
    print(f"fluid load {fy:.4e} N, rho g V_disks {b_disks:.4e}, rho g V_f {b_true:.4e} "
          f"(ratio {b_disks / b_true:.3f}); neutral body rose {still.rise[-1] * 1e3:.3f} mm")
    assert abs(fy / b_disks - 1) < 0.03
    assert b_disks / b_true > 1.5
    _, _, light = body_run(tmp_path, foam_env, 0.5)
    print(f"light body rose {light.rise[-1] * 1e3:.3f} mm, "
          f"rotations {np.degrees(np.abs(still.angle).max()):.3f}, {np.degrees(np.abs(light.angle).max()):.3f} deg")
    assert light.rise[-1] > 2e-3
    assert abs(still.rise).max() < 0.05 * light.rise[-1]
    assert np.degrees(np.abs(still.angle).max()) < 0.2


def test_held_body_gets_the_buoyancy_of_its_disks(tmp_path, foam_env):
    """The same body held still (fix rigid's force and torque off) in the still water:
    the fluid's vertical load on its spheres (as LIGGGHTS gets it, scaled by the 2D
    sphere-over-disk ratio s) is the buoyancy of its overlapping disks, s rho g N pi
    (c R)^2 t, to 1 % (measured 1.0000), twice s rho g V_f of what it displaces: the
    excess DEM/bodies.in takes back."""
    info, fy, rec = body_run(tmp_path, foam_env, 1.0, held=True)
    # LIGGGHTS's world: the coupling scales a disk's load by s = 4R / (3 t c^2) (1.088 here)
    s2d = info["scale"]
    b_disks, b_true = s2d * RHO * G * info["disk_volume"], s2d * RHO * G * info["fluid_volume"]
    print(f"held: fluid load {fy:.5e} N = {fy / b_disks:.4f} rho g V_disks = {fy / b_true:.4f} rho g V_f; "
          f"moved {abs(rec.rise).max() * 1e9:.1f} nm")
    assert abs(rec.rise).max() < 1e-8
    assert abs(fy / b_disks - 1) < 0.01 and fy / b_true > 1.9


def test_union_of_the_disks_and_the_lattices():
    """ekijoka structures' volumes: the union of one disk is pi r^2 to 0.5 % (a grid of
    r/40), of two disks a distance d apart pi r^2 + the lens' complement exactly to 0.5 %;
    the shipped footing (2 x 24 spheres) and pipe (81) overlap 1.81 x and 2.06 x their
    union."""
    import pytest

    from ekijoka.cases import structures as st

    r = 0.0007
    one = st.union_area(np.array([0.0]), np.array([0.0]), r)
    assert one == pytest.approx(np.pi * r**2, rel=0.005)
    d = 0.0008
    lens = 2 * r**2 * np.arccos(d / (2 * r)) - d / 2 * np.sqrt(4 * r**2 - d**2)
    two = st.union_area(np.array([0.0, d]), np.array([0.0, 0.0]), r)
    assert two == pytest.approx(2 * np.pi * r**2 - lens, rel=0.005)
    x, y = st.footing_lattice(0.16, 0.18, 0.04, 2, 0.0008, 0.001)
    assert len(x) == 48 and len(x) * np.pi * r**2 / st.union_area(x, y, r) == pytest.approx(1.81, abs=0.01)
    x, y = st.pipe_lattice(0.04, 0.02, 0.01, 0.0008, 0.001)
    assert len(x) == 81 and len(x) * np.pi * r**2 / st.union_area(x, y, r) == pytest.approx(2.06, abs=0.01)
    assert np.hypot(x - 0.04, y - 0.02).max() <= 0.004 + 1e-12
