"""Particles that LIGGGHTS inserts during the run, and tags with gaps (issue 15, item 3):
they take part as the particles created at the start do."""
import numpy as np
import pytest

from ekijoka.readers import read_particles
from ekijoka.cases import BoxCase, deck_header, run_solver

H, NU = 1e-3, 1e-4          # 1 mm cells, a liquid 100 times as viscous as water
DT = 5e-4                   # nu dt / h^2 = 0.05
D, RHO_S = 4 * H, 2000.0    # d/h = 4, specific gravity 2: Stokes u_t 0.087 m/s, Re ~ 3
X0 = (6 * H, 6 * H, 11 * H)
IB = 'deck "DEM/in.liggghts";\nimmersedBoundary { virtualMass 1.5; referenceDensity 1000; }\n'
COUPLING = "fix integr all nve/sphere\nfix cfd all couple/cfd couple_every 1 mpi\n" \
           "fix cfd2 all couple/cfd/force transfer_density yes\n"


def tank(root, body, end_time, write_every=5):
    deck = deck_header((0, 0, 0), (12 * H, 12 * H, 16 * H), dt=DT / 10, kn=10.0, kt=2.5, gamman=0.01,
                       gammat=0.005) + body + COUPLING
    return BoxCase(root, hi=(12 * H, 12 * H, 16 * H), cells=(12, 12, 16), deck=deck, delta_t=DT,
                   end_time=end_time, write_interval=write_every * DT, single_phase=True, nu=NU,
                   dem_properties=IB).write()


def test_an_inserted_particle_settles_as_one_created_at_the_start(tmp_path, foam_env):
    """fix insert/pack puts a sphere of specific gravity 2 into a viscous liquid at rest
    after 10 fluid steps; a run that creates the same sphere at the start is the reference.
    With the virtual mass given to the inserted sphere too, it reports its own density and
    its velocity history matches the reference's to 2 % of the settling speed (the inserted
    one falls one DEM step before the fluid sees it); before, its density read 500 kg/m^3
    (the virtual mass taken off a particle it was never added to) and the run blew up."""
    settle = 0.03
    # a region of a quarter cell around X0 (insert/pack picks the centre in it)
    box = " ".join("%r %r" % (x - H / 8, x + H / 8) for x in X0)
    inserted = tank(tmp_path / "inserted", f"""region insreg block {box} units box volume_limit 1e-14
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant {RHO_S!r} radius constant {D / 2!r}
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes all_in no start 100 particles_in_region 1 region insreg
""", settle + 10 * DT)
    run_solver(inserted.root, foam_env, solver="pimpleIbDemFoam")
    ins = read_particles(inserted.root / "postProcessing/particles.csv").trajectory(1)
    # the reference: the same sphere created at the start where the insertion put it
    x_ins = tuple(float(ins[k][0]) for k in ("x", "y", "z"))
    created = tank(tmp_path / "created", "create_atoms 1 single %r %r %r units box\n" % x_ins
                   + f"set atom 1 diameter {D!r} density {RHO_S!r}\n", settle)
    run_solver(created.root, foam_env, solver="pimpleIbDemFoam")
    ref = read_particles(created.root / "postProcessing/particles.csv").trajectory(1)
    assert np.allclose(ins["density"], RHO_S), ins["density"]
    t_ins = ins["time"][0]
    print("inserted at", t_ins, "at", x_ins)
    assert abs(t_ins - 10 * DT) < 1e-9 and np.abs(np.subtract(x_ins, X0)).max() < H / 8
    common = np.intersect1d(np.round(ref["time"], 9), np.round(ins["time"] - 10 * DT, 9))
    assert len(common) >= 5
    vr = np.interp(common, ref["time"], ref["vz"])
    vi = np.interp(common + 10 * DT, ins["time"], ins["vz"])
    u_t = -ref["vz"][-1]
    print("settling speed", u_t, "largest difference", np.abs(vi - vr).max() / u_t)
    # it settles: Stokes gives 0.087 m/s unbounded; the tank, 3 d wide, holds it to ~40 %
    assert 0.3 * 0.087 < u_t < 0.087
    assert np.abs(vi - vr).max() < 0.02 * u_t


def test_a_deleted_tag_leaves_the_others_as_they_were(tmp_path, foam_env):
    """Three spheres created, the middle one deleted before the run (tags 1 and 3 stay: a
    gap), against two spheres created with tags 1 and 2 at the same places: the same
    settling to 1e-9 of the speed, through the writes and the guards' state (which gathers
    by tag)."""
    a, b, c = (4 * H, 6 * H, 11 * H), (6 * H, 6 * H, 6 * H), (8.5 * H, 6 * H, 10 * H)
    make = "".join("create_atoms 1 single %r %r %r units box\n" % p for p in (a, b, c))
    gap = tank(tmp_path / "gap", make + f"set group all diameter {D!r} density {RHO_S!r}\n"
               "group gone id 2\ndelete_atoms group gone compress no\n", 20 * DT)
    make2 = "".join("create_atoms 1 single %r %r %r units box\n" % p for p in (a, c))
    ref = tank(tmp_path / "ref", make2 + f"set group all diameter {D!r} density {RHO_S!r}\n", 20 * DT)
    for case in (gap, ref):
        run_solver(case.root, foam_env, solver="pimpleIbDemFoam")
    g = read_particles(gap.root / "postProcessing/particles.csv")
    r = read_particles(ref.root / "postProcessing/particles.csv")
    assert list(g.ids) == [1, 3]
    for tg, tr in ((1, 1), (3, 2)):
        vg, vr = g.trajectory(tg)["vz"], r.trajectory(tr)["vz"]
        print(tg, vg[-1], vr[-1])
        assert vr[-1] < -0.01                    # they move
        assert np.abs(vg - vr).max() < 1e-9 * abs(vr[-1])


@pytest.mark.parametrize("nprocs", [1, 2], ids=["1rank", "2ranks"])
def test_a_particle_lost_mid_run_leaves_the_others_going(tmp_path, foam_env, nprocs):
    """A sphere thrown down through the floor of LIGGGHTS's box (which stops 5 cells above
    the mesh's floor; `thermo_modify lost ignore`) is deleted by LIGGGHTS mid-run, its tag
    leaving a gap (on 2 ranks on rank 0, the others on both): the run goes on with the
    other two, their densities their own, and they settle near where they do in a run
    where it never was (measured 5 % and 15 % of their speed at the end, 1 and 2 ranks
    alike: it stirred the liquid for the 5 ms it was there; 25 % allowed, a check that the
    run goes on sanely, not an exact one)."""
    a, c, lost = (4 * H, 6 * H, 11 * H), (8.5 * H, 6 * H, 10 * H), (4 * H, 9.5 * H, 5.6 * H)
    floor, end = 5 * H, 40 * DT

    def run_with(centres, extra=""):
        make = "".join("create_atoms 1 single %r %r %r units box\n" % p for p in centres)
        deck = deck_header((0, 0, floor), (12 * H, 12 * H, 16 * H), dt=DT / 10, kn=10.0, kt=2.5,
                           gamman=0.01, gammat=0.005) + make \
            + f"set group all diameter {D!r} density {RHO_S!r}\n" + extra \
            + "thermo_modify lost ignore norm no\n" + COUPLING
        case = BoxCase(tmp_path / f"n{len(centres)}", hi=(12 * H, 12 * H, 16 * H), cells=(12, 12, 16),
                       deck=deck, delta_t=DT, end_time=end, write_interval=5 * DT, single_phase=True,
                       nu=NU, dem_properties=IB, decomposition=(2, 1, 1)).write()
        run_solver(case.root, foam_env, solver="pimpleIbDemFoam", nprocs=nprocs)
        return read_particles(case.root / "postProcessing/particles.csv")

    three = run_with((a, c, lost), "group down id 3\nvelocity down set 0 0 -0.3 units box\n")
    two = run_with((a, c))
    gone = three.trajectory(3)
    print("particle 3 last written at t =", gone["time"][-1], "z =", gone["z"][-1])
    assert gone["time"][-1] < end / 2 and gone["z"][-1] < floor          # lost on its way out
    last = three.at(three.times[-1])
    assert three.times[-1] == pytest.approx(end) and sorted(last["id"]) == [1, 2]
    assert np.allclose(last["density"], RHO_S) and np.all(np.isfinite(last["vz"]))
    for tag in (1, 2):
        v3, v2 = three.trajectory(tag)["vz"][-1], two.trajectory(tag)["vz"][-1]
        print(tag, "vz with the lost one", v3, "without", v2)
        assert v2 < -0.01 and abs(v3 - v2) < 0.25 * abs(v2)
