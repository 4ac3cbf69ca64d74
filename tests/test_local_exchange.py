"""exchange local (localExchange.H): each rank holds the particles near its cells. The
particles follow the same paths on 1 and 2 ranks (those across the processor boundary
included), and the bytes a rank sends per coupling step follow the particles near its
boundary, not the number of particles."""
import re

import numpy as np
import pytest

import ekijoka
from ekijoka.cases import BoxCase, deck_header, run_solver

T = 0.005          # 2D: the mesh's thickness [m]
D = 0.02           # particle diameter [m]: d/h = 4 on 5 mm cells
# PCG to 1e-12 with relTol 0: the 1- and 2-rank solves then differ by round-off only
TIGHT = "solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0;"


def box_case(root, centres, density, exchange, nprocs, end_time, ib="", decomposition=None):
    """A 2D tank of water (0.2 m x 0.2 m, 40 x 40 cells) with particles of d = 20 mm at
    the given (x, y) centres, cut into nprocs pieces in x."""
    deck = deck_header((0, 0, 0), (0.2, 0.2, T), gravity=(0, -1, 0), periodic="f f p", dt=1e-5)
    for x, y in centres:
        deck += f"create_atoms 1 single {x!r} {y!r} {T / 2!r} units box\n"
    deck += (f"set group all diameter {D!r} density {density!r}\n"
             "fix walls all wall/gran model hooke/stiffness tangential history primitive type 1 "
             "yplane 0.0 absolute_damping on\n"
             "fix integr all nve/sphere\n"
             "fix cfd all couple/cfd couple_every 1 mpi\n"
             "fix cfd2 all couple/cfd/force transfer_density yes\n")
    props = (f'deck "DEM/in.liggghts";\nexchange {exchange};\n'
             f"immersedBoundary {{ {ib} }}\n")
    return BoxCase(root, hi=(0.2, 0.2, T), cells=(40, 40, 1), deck=deck, dem_properties=props,
                   end_time=end_time, write_interval=end_time, delta_t=1e-3, g=(0.0, -9.81, 0.0),
                   empty_z=True, pressure_solver=TIGHT,
                   decomposition=decomposition or (nprocs, 1, 1)).write()


def final_state(case):
    end = ekijoka.read_particles(case.root / "postProcessing/particles.csv")
    last = end.at(end.times.max())
    return (np.c_[last["id"]], np.c_[last["x"], last["y"]], np.c_[last["vx"], last["vy"]])


def traffic_per_rank(stdout):
    """{rank: (sent, received)} bytes per coupling step, from the solver's end line."""
    line = next(l for l in stdout.splitlines() if "exchange traffic per rank per coupling step" in l)
    return {int(r): (float(s), float(v)) for r, s, v in
            re.findall(r"rank (\d+) sent ([-+0-9.e]+) received ([-+0-9.e]+)", line)}


# Sinking particles (SG 2, the virtual mass of the coupled scenes): two across the cut
# at x = 0.1 m, one touching it, two away from it; 30 steps of 1 ms
SINKING = [(0.1, 0.10), (0.097, 0.15), (0.108, 0.05), (0.04, 0.12), (0.16, 0.08)]
VIRTUAL_MASS = "virtualMass 1.5; referenceDensity 1000;"


@pytest.fixture(scope="module")
def sinking_runs(tmp_path_factory, foam_env):
    root = tmp_path_factory.mktemp("local")
    runs = {}
    for exchange, n in (("local", 1), ("local", 2), ("allToAll", 1), ("allToAll", 2)):
        case = box_case(root / f"{exchange}{n}", SINKING, 2000.0, exchange, n, 0.03, ib=VIRTUAL_MASS)
        runs[exchange, n] = (case, run_solver(case.root, foam_env, n))
    return runs


def test_local_exchange_on_one_rank_is_all_to_all_bit_for_bit(sinking_runs):
    # one rank holds every particle in tag order either way, and the loads reach LIGGGHTS
    # unchanged (no sum with other ranks' zeros): the same doubles
    a, b = (final_state(sinking_runs[k, 1][0]) for k in ("local", "allToAll"))
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)


def test_local_exchange_two_ranks_follow_one_rank(sinking_runs):
    ids1, x1, v1 = final_state(sinking_runs["local", 1][0])
    ids2, x2, v2 = final_state(sinking_runs["local", 2][0])
    np.testing.assert_array_equal(ids1, ids2)
    assert np.abs(v1[:, 1]).min() > 0.02                 # they have been sinking
    # 1 and 2 ranks differ by the round-off of the pressure solve's sums over the
    # ranks' cells (PCG to 1e-12, relTol 0): measured 3e-17 m and 5.7e-15 m/s at 0.03 s,
    # as with allToAll, the particles across the cut (the first three) included; the
    # bounds leave room for another machine's round-off, far below the 1e-5 m/s the
    # issue measured on particleBlock over 0.1 s with its 315 particles in contact
    np.testing.assert_allclose(x2, x1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(v2, v1, rtol=0, atol=1e-10)
    # local and allToAll on 2 ranks: the same two shares summed (a + b = b + a), the
    # same doubles (measured)
    _, xa, va = final_state(sinking_runs["allToAll", 2][0])
    np.testing.assert_array_equal(x2, xa)
    np.testing.assert_array_equal(v2, va)


def test_local_two_ranks_follow_one_rank_when_liggghts_cuts_elsewhere(tmp_path, foam_env):
    """LIGGGHTS cut in x by the deck's own processors, OpenFOAM in y: particle 5, thrown
    at 0.1 m/s across LIGGGHTS's cut far below OpenFOAM's, moves to a rank that never
    had it (none of its cells there) and must take its old velocity along for the
    virtual mass's lagged acceleration; three more sink across OpenFOAM's cut."""
    centres = [(0.1, 0.103), (0.06, 0.1015), (0.103, 0.15), (0.04, 0.16), (0.0985, 0.05)]
    finals = {}
    for n in (1, 2):
        case = box_case(tmp_path / f"cut{n}", centres, 2000.0, "local", n, 0.05, ib=VIRTUAL_MASS,
                        decomposition=(1, n, 1))
        deck = case.root / "DEM/in.liggghts"
        text = deck.read_text()
        if n == 2:
            text = text.replace("region box", "processors 2 1 1\nregion box", 1)
        deck.write_text(text + "group mover id 5\nvelocity mover set 0.1 0 0 units box\n")
        out = run_solver(case.root, foam_env, n).stdout
        finals[n] = final_state(case)
    assert "sub-boxes differ from OpenFOAM's" in out
    (ids1, x1, v1), (ids2, x2, v2) = finals[1], finals[2]
    np.testing.assert_array_equal(ids1, ids2)
    assert x1[4, 0] > 0.1                                # particle 5 crossed x = 0.1
    # measured: 1.5e-16 m and 5.3e-15 m/s (2.7e-5 m and 1.0e-3 m/s when the new
    # holder started particle 5's acceleration from zero)
    np.testing.assert_allclose(x2, x1, rtol=0, atol=1e-12)
    np.testing.assert_allclose(v2, v1, rtol=0, atol=1e-10)


def test_local_exchange_says_liggghts_follows_openfoam(sinking_runs):
    out = sinking_runs["local", 2][1].stdout
    assert "LIGGGHTS's sub-boxes are OpenFOAM's" in out


# Neutral particles at rest (they stay put): four near the cut, and in the larger case
# 24 more away from it
NEAR = [(0.1, 0.1), (0.092, 0.05), (0.11, 0.15), (0.1, 0.185)]
FAR = [(x, y) for x in (0.025, 0.06, 0.14, 0.175) for y in (0.03, 0.06, 0.09, 0.12, 0.15, 0.18)]


def test_local_bytes_follow_the_particles_near_the_cut_not_n(tmp_path, foam_env):
    traffic = {}
    for exchange in ("local", "allToAll"):
        for name, centres in (("near", NEAR), ("all", NEAR + FAR)):
            case = box_case(tmp_path / f"{exchange}_{name}", centres, 1000.0, exchange, 2, 0.01)
            traffic[exchange, name] = traffic_per_rank(run_solver(case.root, foam_env, 2).stdout)
    n_near, n_all = len(NEAR), len(NEAR + FAR)
    for rank in (0, 1):
        near, everything = traffic["local", "near"][rank], traffic["local", "all"][rank]
        # the same particles near the cut: the same bytes (sizes, particles within the
        # halo, their loads, the probes across the cut), whatever the rest
        assert everything == pytest.approx(near, rel=1e-9)
        assert 0 < near[0] < 2000
        # (measured: 665 and 729 bytes on the two ranks in both cases, with the
        # sums of the buoyancy's sum(phiS V) for the particles across the cut)
        # allToAll moves arrays of the largest tag: 7 times the particles, 5.7 times the
        # bytes (the probes across the cut stay the same)
        a_near, a_all = traffic["allToAll", "near"][rank], traffic["allToAll", "all"][rank]
        assert a_all[0] / a_near[0] > 0.7 * n_all / n_near
        assert a_all[0] > 10 * everything[0]


def test_bench_ranks_reads_the_per_rank_traffic_line():
    from ekijoka.bench.ranks import rank_traffic
    log = ("ekijoka: exchange traffic per coupling step [bytes]: sent 1748 received 1748 (largest rank)\n"
           "ekijoka: exchange traffic per rank per coupling step [bytes]: rank 0 sent 1388 received 1748; "
           "rank 1 sent 1748 received 1388\n")
    assert rank_traffic(log) == {0: (1388.0, 1748.0), 1: (1748.0, 1388.0)}
    assert rank_traffic("ekijoka: exchange traffic per coupling step [bytes]: sent 0 received 0\n") == {}


def test_bench_ranks_plot_shows_the_tables_numbers(tmp_path):
    from ekijoka.bench.ranks import plot
    # rows as run_ranks makes them: the bars must be the table's bytes (mean over the
    # ranks) and speed-ups, whatever the machine measured
    traffic = [dict(exchange=ex, np=np_, rank=k, sent_bytes=b, received_bytes=b, timed=np_ < 4)
               for ex, np_, sent in (("allToAll", 1, [0]), ("local", 1, [0]), ("allToAll", 2, [88200, 88200]),
                                     ("local", 2, [1552, 1840]), ("local", 4, [7166, 9082, 9370, 7166]))
               for k, b in enumerate(sent)]
    timing = [dict(solver=s, kind=k, np=np_, s_per_step=t, speedup=u, of_stock_speedup=u / (1.47 if np_ == 2 else 1),
                   load_avg=0.4)
              for s, k, np_, t, u in (("interFoam (stock)", "stock", 1, 0.054, 1.0),
                                      ("interFoam (stock)", "stock", 2, 0.0366, 1.47),
                                      ("interIbDemFoam, local", "local", 1, 0.0765, 1.0),
                                      ("interIbDemFoam, local", "local", 2, 0.0454, 1.69))]
    plotted = plot(traffic, timing, tmp_path / "ranks.png")
    assert (tmp_path / "ranks.png").stat().st_size > 10_000
    assert plotted["bytes", "allToAll", 2] == 88200 and plotted["bytes", "local", 2] == 1696
    assert plotted["bytes", "local", 4] == (7166 + 9082 + 9370 + 7166) / 4
    assert ("bytes", "allToAll", 1) not in plotted     # serial: nothing sent, nothing to draw on a log axis
    assert plotted["speedup", "interIbDemFoam, local", 2] == 1.69
    assert plotted["speedup", "interFoam (stock)", 2] == 1.47
    assert ("speedup", "interFoam (stock)", 1) not in plotted   # 1 by definition: the axis line


@pytest.mark.parametrize("exchange", ["local", "allToAll"])
def test_particle_leaving_the_mesh_on_two_ranks_stops_with_the_last_good_state(tmp_path, foam_env, exchange):
    """test_guards' particle thrown out of the mesh (z = 0.1 m) at step 16, on 2 ranks (cut
    in z): every rank agrees on the stop (with local only the rank holding the particle
    sees it), and the last good step is written. Both hung or aborted before (a reduction
    made by one rank only)."""
    from test_guards import one_particle
    c = BoxCase(tmp_path / "leave", deck=one_particle(z=0.07, velocity=(0, 0, 2), box_hi=(0.1, 0.1, 0.2)),
                end_time=0.05, write_interval=1,
                dem_properties=f'deck "DEM/in.liggghts";\ncouplingInterval 1;\nexchange {exchange};\n').write()
    proc = run_solver(c.root, foam_env, nprocs=2, check=False, timeout=300)
    errors = [l for l in (proc.stdout + proc.stderr).splitlines() if l.startswith("ekijoka: error:")]
    assert len(errors) == 1, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "run stopped at step 16 (t = 0.016 s): particle 1 left the mesh" in errors[0]
    assert "last in cell" in errors[0] and "written to 0.015/" in errors[0]
    for rank in (0, 1):
        assert (c.root / f"processor{rank}/0.015/uniform/ekijokaCoupling").is_file()
