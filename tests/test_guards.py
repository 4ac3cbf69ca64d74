"""Guards (issue 6, items 2 and 3): an unstable set-up is refused before the run with its
numbers and the fix (or adapted where adjustTimeStep asks for it); a NaN, a blow-up or a
particle leaving the mesh stops the run with a diagnosis and the last good state."""
import math
import re

import numpy as np
import pytest
from foamlib import FoamFile

from ekijoka.readers import read_internal_field
from ekijoka.cases import DECK_FOOTER, BoxCase, deck_header, error_lines, run_solver

D, RHO = 0.01, 2500.0
MASS = RHO * math.pi / 6 * D**3


def one_particle(kn=1.0e4, z=0.05, velocity=None, box_hi=(0.1, 0.1, 0.1), d=D, density=RHO):
    deck = deck_header((0, 0, 0), box_hi, kn=kn)
    deck += f"create_atoms 1 single 0.05 0.05 {z} units box\nset atom 1 diameter {d} density {density}\n"
    if velocity:
        deck += "velocity all set %r %r %r units box\n" % velocity
    return deck + DECK_FOOTER


def solver_output(case, env, nprocs=1):
    proc = run_solver(case.root, env, nprocs=nprocs, check=False)
    return proc, proc.stdout + proc.stderr


def number_after(text, label):
    m = re.search(re.escape(label) + r"\s*([-+0-9.eE]+)", text)
    assert m, f"{label!r} not in: {text[-3000:]}"
    return float(m.group(1))


def single_error(proc):
    assert proc.returncode != 0
    lines = error_lines(proc)
    assert len(lines) == 1, lines
    print(lines[0])
    return lines[0]


# --- before the run ----------------------------------------------------------------------

def test_contact_duration_from_liggghts_and_coupling_note(tmp_path, foam_env):
    """The log states the contact duration of the deck's hooke/stiffness parameters (asked
    from LIGGGHTS): t_c = pi/sqrt(k/m - (gamma/2m)^2) with m_eff = m for one particle (it
    meets only walls); a coupling interval longer than that is noted, not refused."""
    c = BoxCase(tmp_path / "ok", deck=one_particle(), delta_t=2e-3, end_time=4e-3).write()
    proc, out = solver_output(c, foam_env)
    assert proc.returncode == 0, out[-2000:]
    k, gamma, m = 1.0e4, 0.5, MASS
    t_c = math.pi / math.sqrt(k / m - (gamma / (2 * m)) ** 2)
    assert number_after(out, "contact duration") == pytest.approx(t_c, rel=1e-5)
    assert "coupling interval 0.002 s is longer than a contact" in out


def test_dem_step_above_the_contact_limit_is_refused(tmp_path, foam_env):
    """kn 1e8 N/m on a 1.3 g particle: omega = sqrt(k/m) = 2.8e5 /s, critical step
    2/omega = 7.2e-6 s; the deck's 1e-5 s is above 0.2 of it."""
    c = BoxCase(tmp_path / "stiff", deck=one_particle(kn=1.0e8)).write()
    line = single_error(run_solver(c.root, foam_env, check=False))
    omega = math.sqrt(1.0e8 / MASS - (0.5 / (2 * MASS)) ** 2)
    assert "DEM/in.liggghts: timestep:" in line
    assert number_after(line, "critical step 2/omega =") == pytest.approx(2 / omega, rel=1e-5)
    assert number_after(line, "fix: set timestep") == pytest.approx(0.4 / omega, rel=1e-5)


def test_fluid_courant_number_of_a_fixed_step_is_refused(tmp_path, foam_env):
    """2 m/s through 25 mm cells at deltaT 0.02 s: Co = U dt/h = 1.6 > 1."""
    c = BoxCase(tmp_path / "co", deck=one_particle(), delta_t=0.02, end_time=0.04).write()
    u = c.root / "0/U"
    u.write_text(re.sub(r"internalField uniform \([^)]*\)", "internalField uniform (2 0 0)", u.read_text()))
    line = single_error(run_solver(c.root, foam_env, check=False))
    assert "system/controlDict: deltaT:" in line and "Courant number is" in line
    assert number_after(line, "Courant number is") == pytest.approx(1.6, rel=1e-5)
    assert number_after(line, "fix: set deltaT") == pytest.approx(0.02 * 0.5 / 1.6, rel=1e-5)


def ib_case(root, delta_t, adjust=False, d=0.04, speed=5.0, end_time=None):
    """10^3 cells (h = 10 mm) of water, one resolved particle moving at `speed` m/s."""
    deck = one_particle(d=d, velocity=(speed, 0, 0), z=0.05)
    return BoxCase(root, cells=(10, 10, 10), deck=deck, delta_t=delta_t, adjust_time_step=adjust,
                   end_time=end_time or 2 * delta_t,
                   dem_properties='deck "DEM/in.liggghts";\nimmersedBoundary { }\n').write()


def test_particle_courant_number_of_a_fixed_step_is_refused(tmp_path, foam_env):
    """5 m/s at deltaT 4 ms over 10 mm cells: the particle jumps 2 cells per coupling."""
    c = ib_case(tmp_path / "jump", delta_t=4e-3)
    line = single_error(run_solver(c.root, foam_env, check=False))
    assert number_after(line, "crosses") == pytest.approx(2.0, rel=1e-9)
    assert number_after(line, "fix: set deltaT") == pytest.approx(1e-3, rel=1e-9)


def test_particle_courant_number_adapts_with_adjust_time_step(tmp_path, foam_env):
    """The same with adjustTimeStep (maxCo 0.5): the step becomes 0.5 h/v = 1 ms, and the
    log says why."""
    c = ib_case(tmp_path / "adapt", delta_t=4e-3, adjust=True, end_time=2e-3)
    proc, out = solver_output(c, foam_env)
    assert proc.returncode == 0, out[-2000:]
    first = re.search(r"ekijoka: deltaT = (\S+) \((\d+) DEM steps; limited by the particle Courant", out)
    assert first, out[-3000:]
    assert float(first.group(1)) == pytest.approx(1e-3, rel=1e-9)


def test_disk_the_fluid_sees_too_small_is_refused(tmp_path, foam_env):
    """2D, d/h = 4 but fluidRadiusRatio 0.5: the fluid's disk is 2 cells across < 2.31."""
    from ekijoka.cases.hard import IB, Particle, tank
    hc = tank(tmp_path / "disk", "small disk", 0.1, 0.1, [Particle(0.05, 0.05)], end_time=2e-3,
              ib=IB.replace("{", "{ fluidRadiusRatio 0.5;", 1))
    line = single_error(run_solver(hc.root, foam_env, check=False))
    assert "diameter:" in line and "is 2 cells across as the fluid sees it" in line
    assert "at least 2.31" in line and "fluidRadiusRatio 0.5" in line


def test_particle_too_small_for_the_immersed_boundary_is_refused(tmp_path, foam_env):
    """d/h = 2 < 2.52: no cell would be fully inside the particle."""
    c = ib_case(tmp_path / "small", delta_t=1e-3, d=0.02, speed=0.0)
    line = single_error(run_solver(c.root, foam_env, check=False))
    assert "diameter:" in line and "is 2 cells across" in line and "at least 2.52" in line


# --- during the run ----------------------------------------------------------------------

def test_particle_leaving_the_mesh_stops_with_the_last_good_state(tmp_path, foam_env):
    """A particle thrown up at 2 m/s from z = 0.07 m in a DEM box higher than the mesh
    leaves the mesh (z = 0.1 m) at t = (2 - sqrt(4 - 2 g 0.03))/g = 0.0156 s: step 16 of
    1 ms. The run stops there; step 15 is written (fluid fields, uniform/time, the DEM
    restart and the coupling state with the particle where free fall puts it). The case
    writes its fields with 6 digits: the coupling state keeps 17 all the same."""
    c = BoxCase(tmp_path / "leave", deck=one_particle(z=0.07, velocity=(0, 0, 2), box_hi=(0.1, 0.1, 0.2)),
                end_time=0.05, write_interval=1).write()
    FoamFile(c.root / "system/controlDict")["writePrecision"] = 6
    line = single_error(run_solver(c.root, foam_env, check=False))
    assert "run stopped at step 16 (t = 0.016 s): particle 1 left the mesh" in line
    assert "last in cell" in line and "written to 0.015/" in line
    good = c.root / "0.015"
    for name in ("U", "p_rgh", "alpha.water", "phi", "uniform/liggghts.restart", "uniform/ekijokaCoupling"):
        assert (good / name).is_file(), name
    assert not (c.root / "0.016").exists(), "the broken step was written"
    assert "index 15;" in (good / "uniform/time").read_text()
    assert np.all(np.isfinite(read_internal_field(good / "U")))
    state = (good / "uniform/ekijokaCoupling").read_text()
    num = r"([-+0-9.eE]+)"
    z = float(re.search(rf"demPosition\s+1\s*\(\s*\(\s*{num}\s+{num}\s+{num}\s*\)", state).group(3))
    t = 0.015
    # written at full precision (17 digits), whatever the case's writePrecision: 6
    # digits would miss by up to 5e-7 (z = 0.0989...)
    assert z == pytest.approx(0.07 + 2 * t - 0.5 * 9.81 * t * t, rel=1e-12)


def light_particle(root, virtual_mass):
    """SG 0.3 disk (d/h 6) released in 2D water: the explicit load of a light particle
    diverges without the virtual-mass term (loadModel.H)."""
    w, t, n = 0.06, 0.025, 18
    deck = deck_header((0, 0, 0), (w, w, t), gravity=(0, -1, 0), periodic="f f p") \
        + f"create_atoms 1 single 0.03 0.03 {t / 2} units box\nset atom 1 diameter 0.02 density 300\n" \
        + DECK_FOOTER
    ib = "immersedBoundary { virtualMass 1.5; referenceDensity 1000; }" if virtual_mass else "immersedBoundary { }"
    return BoxCase(root, hi=(w, w, t), cells=(n, n, 1), g=(0.0, -9.81, 0.0), empty_z=True, sigma=0.0,
                   deck=deck, dem_properties=f'deck "DEM/in.liggghts";\n{ib}\n',
                   end_time=0.04, write_interval=1, delta_t=1e-3).write()


def test_blow_up_stops_the_run_and_virtual_mass_prevents_it(tmp_path, foam_env):
    """Without virtual mass the light particle's speed grows geometrically and passes the
    stated bound 10 (sqrt(2 g L) + U0) within a few steps: the run stops naming the
    particle, the step and the bound, and the last good particle is below the bound. With
    virtualMass 1.5 the same case runs its 40 steps."""
    bad = light_particle(tmp_path / "blow", virtual_mass=False)
    line = single_error(run_solver(bad.root, foam_env, check=False))
    m = re.search(r"run stopped at step (\d+) \(t = (\S+) s\): particle 1 at .* moves at (\S+) m/s, "
                  r"above the bound (\S+) m/s", line)
    assert m, line
    step, speed, bound = int(m.group(1)), float(m.group(3)), float(m.group(4))
    diagonal = math.sqrt(2 * 0.06**2 + 0.025**2)
    assert bound == pytest.approx(10 * math.sqrt(2 * 9.81 * diagonal), rel=1e-5)
    assert speed > bound and step < 40
    good = re.search(r"written to (\S+)/;", line).group(1)
    state = (bad.root / good / "uniform/ekijokaCoupling").read_text()
    v = [float(x) for x in re.search(r"demVelocity\s+1\s*\(\s*\(([^)]*)\)", state).group(1).split()]
    assert math.hypot(*v) < bound
    ok = light_particle(tmp_path / "stable", virtual_mass=True)
    out = run_solver(ok.root, foam_env).stdout
    # 300 + 1.5 x 1000 kg/m^3 is under twice the fluid's: said at the start, with the fix
    warn = re.search(r"warning: the lightest particle \((\S+) kg/m\^3\) integrates (\S+) times.*virtualMass (\S+);", out)
    assert warn, out[-3000:]
    assert float(warn.group(1)) == pytest.approx(300) and float(warn.group(2)) == pytest.approx(1.8)
    assert float(warn.group(3)) == pytest.approx(1.7)


def test_fluid_faster_than_the_bound_stops_the_run(tmp_path, foam_env):
    """The fluid guard: a 2D water column collapses beside a disk held still (setforce
    0). The air over the column's corner moves at 1.04 m/s after the first step and
    faster as the column falls (1.13 m/s at step 8, measured): with guards.maxVelocity
    1.1 m/s the run stops after a few steps, naming |U|, the bound, the key and the cell;
    the last good step is written, its U finite and under the bound."""
    w, t, n, bound = 0.06, 0.025, 18, 1.1
    deck = deck_header((0, 0, 0), (w, w, t), gravity=(0, -1, 0), periodic="f f p") \
        + f"create_atoms 1 single 0.045 0.03 {t / 2} units box\nset atom 1 diameter 0.02 density 2500\n" \
        + "fix hold all setforce 0 0 0\n" + DECK_FOOTER
    c = BoxCase(tmp_path / "fast", hi=(w, w, t), cells=(n, n, 1), g=(0.0, -9.81, 0.0), empty_z=True, sigma=0.0,
                deck=deck, dem_properties=f'deck "DEM/in.liggghts";\nguards {{ maxVelocity {bound}; }}\n',
                water_box=((0, 0, 0), (0.02, 0.04, t)), end_time=0.04, write_interval=1, delta_t=1e-3).write()
    line = single_error(run_solver(c.root, foam_env, check=False))
    m = re.search(r"run stopped at step (\d+) \(t = \S+ s\): \|U\| = (\S+) m/s, above the bound (\S+) m/s "
                  r"\(guards.maxVelocity\), in cell \d+ at \(", line)
    assert m, line
    step, speed = int(m.group(1)), float(m.group(2))
    assert float(m.group(3)) == pytest.approx(bound) and speed > bound and 2 <= step <= 10
    good = re.search(r"written to (\S+)/;", line).group(1)
    u = read_internal_field(c.root / good / "U")
    assert np.all(np.isfinite(u)) and 0 < np.linalg.norm(u, axis=1).max() <= bound


@pytest.mark.parametrize("dt, noted", [(1e-3, False), (2e-3, True)])
def test_viscous_number_of_the_forcing_is_noted(tmp_path, foam_env, dt, noted):
    """ten Cate E1 (nu 3.8e-4 m^2/s) at d/h = 6: nu dt/h^2 = 0.06 passes, 0.12 is noted
    with the step that keeps it at 1/16 (E2 at d/h 8 settled 7 % slow at 0.125)."""
    from pathlib import Path
    from ekijoka.bench.settling import tencate_case
    c = tencate_case(Path(tmp_path / "e1"), case="E1", res=6, end_time=dt, dt=dt)
    proc = run_solver(Path(c.root), foam_env)
    note = re.search(r"ekijoka: note: the viscous number nu deltaT/h\^2 is (\S+) .*deltaT (\S+) s keeps", proc.stdout)
    assert bool(note) == noted, proc.stdout[-3000:]
    if noted:
        h = 0.015 / 6
        nu = float(re.search(r"\(nu (\S+) m\^2/s\)", proc.stdout).group(1))
        assert float(note.group(1)) == pytest.approx(nu * dt / h**2, rel=1e-3)
        assert float(note.group(2)) == pytest.approx(0.0625 * h**2 / nu, rel=1e-3)
