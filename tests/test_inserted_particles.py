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


# the two region insertions, each putting one sphere in the region once, at DEM step 100
REGION_INSERTIONS = {
    "pack": "insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes "
            "all_in no start 100 particles_in_region 1 region insreg",
    "rate-region": "insert/rate/region seed 32452867 distributiontemplate pdd nparticles 1 "
                   "particlerate 1000 insert_every 100000 overlapcheck yes all_in no start 100 region insreg",
}


@pytest.mark.parametrize("insertion", list(REGION_INSERTIONS), ids=list(REGION_INSERTIONS))
def test_an_inserted_particle_settles_as_one_created_at_the_start(tmp_path, foam_env, insertion):
    """fix insert/pack (or insert/rate/region) puts a sphere of specific gravity 2 into a
    viscous liquid at rest after 10 fluid steps; a run that creates the same sphere at the
    start is the reference.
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
fix ins all {REGION_INSERTIONS[insertion]}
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


def square_stl(path, x0, x1, y0, y1, z):
    """A horizontal square of two triangles whose normal points down (-z): the insertion
    face of fix insert/stream, which extrudes it against its normal (up)."""
    tris = (((x0, y0), (x0, y1), (x1, y1)), ((x0, y0), (x1, y1), (x1, y0)))
    facets = "".join("facet normal 0 0 -1\nouter loop\n"
                     + "".join(f"vertex {x!r} {y!r} {z!r}\n" for x, y in t) + "endloop\nendfacet\n"
                     for t in tris)
    path.write_text(f"solid face\n{facets}endsolid face\n")


def test_a_streamed_particle_settles_as_one_created_at_the_start(tmp_path, foam_env):
    """fix insert/stream puts the same sphere into the liquid after 10 fluid steps, its
    centre a radius above a face, streaming down at V (near its settling speed). LIGGGHTS
    carries it at V until its centre reaches the face (the stream's release: the
    coupling's loads do not move it until then), then lets it go. It reports its own
    density (virtual mass given to it too), is carried at exactly V, and once free falls
    as the same sphere created at rest at the start where the stream put it: at the same
    heights above the floor (the floor slows both) their speeds agree to 6 % (measured
    4.2 %). Not closer, as the liquid remembers how each got there: its viscous time
    across the tank, (6 mm)^2 / nu = 0.36 s, is longer than the run, and the carried one
    drove it at V for 0.067 s (streamed at 0.1 m/s instead, released faster than it
    settles, they differ by 8 to 10 % at 4.2 to 4.4 mm)."""
    V, every = 0.03, 2700          # extrusion V * every * dt_DEM = 4.05 mm >= d, as LIGGGHTS needs
    z_face = X0[2] - D
    body = f"""fix face all mesh/surface file DEM/face.stl type 1
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant {RHO_S!r} radius constant {D / 2!r}
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 1 particlerate 1000 insert_every {every} overlapcheck no all_in no start 100 vel constant 0 0 {-V!r} insertion_face face
"""
    streamed = tank(tmp_path / "streamed", body, 10 * DT + 0.1, write_every=10)
    square_stl(streamed.root / "DEM/face.stl", X0[0] - H / 8, X0[0] + H / 8, X0[1] - H / 8, X0[1] + H / 8,
               z_face)
    run_solver(streamed.root, foam_env, solver="pimpleIbDemFoam")
    ins = read_particles(streamed.root / "postProcessing/particles.csv").trajectory(1)
    x_ins = tuple(float(ins[k][0]) for k in ("x", "y", "z"))
    created = tank(tmp_path / "created", "create_atoms 1 single %r %r %r units box\n" % x_ins
                   + f"set atom 1 diameter {D!r} density {RHO_S!r}\n", 0.14, write_every=10)
    run_solver(created.root, foam_env, solver="pimpleIbDemFoam")
    ref = read_particles(created.root / "postProcessing/particles.csv").trajectory(1)
    assert np.allclose(ins["density"], RHO_S), ins["density"]
    t, z, vz = ins["time"], ins["z"], ins["vz"]
    assert abs(t[0] - 10 * DT) < 1e-9 and z_face + D / 2 <= z[0] < z_face + D / 2 + 0.1 * H
    carried = z > z_face + 1e-9
    assert carried.sum() >= 3 and np.allclose(vz[carried], -V, rtol=1e-12)
    # the last three records: free for 0.02 s or more, settled (the speed levels off)
    late = slice(-3, None)
    assert z[-1] < z_face - 0.5 * H and ref["z"][-1] < z[-1]
    v_ref = np.interp(z[late], ref["z"][::-1], ref["vz"][::-1])
    print("released at z", z_face, "; speeds at z", z[late], ":", -vz[late], "created:", -v_ref)
    assert np.abs(vz[late] - v_ref).max() < 0.06 * abs(v_ref).max()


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
