"""The seed's method as a preset (issue 14, items 2-4): `ekijoka method seed` (CULtangent
interface, the explicit CUL velocity step clipped to its stencil) on the real-property dam
break and on the coupled scene of particles dropped into water, both at maxCo 0.5.

The interface's own volume, bounds and E1 convergence on Zalesak (32^2 -> 64^2) are
tests/test_vof_thinc.py's; here the momentum step and the preset are what is tested: the
Courant number the log prints stays below 1 (the explicit step this one replaced reached
260), the water volume is kept, alpha stays in [0, 1] and the velocity stays bounded."""
import re
import subprocess

import numpy as np
import pytest

from ekijoka.cases import apply_preset, clone_case
from ekijoka.bench.dambreak import A, DamBreakRun
from ekijoka.readers import read_internal_field, time_dirs

ROUND_OFF = 1e-12


def courants(log):
    return [float(c) for c in re.findall(r"^Courant Number mean: \S+ max: (\S+)", log, re.M)]


def foam_get(case, dict_file, entry, env):
    return subprocess.run(["foamDictionary", "-entry", entry, "-value", dict_file], cwd=case, env=env,
                          capture_output=True, text=True, check=True).stdout.strip().splitlines()[-1]


def test_preset_sets_the_method_in_one_place(tmp_path, foam_env):
    """`ekijoka method seed` writes the preset's entries into a case; an unknown preset
    is one error line."""
    case = clone_case("particleBlock", tmp_path / "pb")
    subprocess.run(["ekijoka", "method", "seed", str(case)], env=foam_env, check=True, capture_output=True)
    assert foam_get(case, "system/fvSolution", 'solvers/alpha.water.*/method', foam_env) == "CULtangent"
    assert foam_get(case, "system/fvSolution", "PIMPLE/momentumAdvection", foam_env) == "explicit"
    assert foam_get(case, "system/fvSchemes", "divSchemes/div(rhoPhi,U)", foam_env) == "Gauss CUL"
    bad = subprocess.run(["ekijoka", "method", "seeed", str(case)], env=foam_env, capture_output=True, text=True)
    assert bad.returncode != 0 and "seeed" in bad.stderr


def test_seed_dam_break_is_stable_at_maxco_half(tmp_path, foam_env):
    """The real dam break (1000/1.2 kg/m3, 4 cells per a) for 1 s with the seed's method
    at maxCo 0.5: the explicit velocity step holds at the interface (about 6 s)."""
    r = DamBreakRun.create(tmp_path / "db", 4, "seed", end_time=1.0, env=foam_env, max_co=0.5,
                           max_delta_t=0.01)
    r.run(foam_env)
    assert r.returncode == 0, r.log[-3000:]
    assert not r.has_nan()
    assert r.end_time() == pytest.approx(1.0, abs=1e-9)
    co = courants(r.log)
    bounds = r.alpha_bounds()
    vol = r.volume()
    drift = float(np.max(np.abs(vol[:, 1] / vol[0, 1] - 1)))
    n = 45 * 4 ** 2
    umax = max(np.linalg.norm(read_internal_field(p / "U", n), axis=1)[read_internal_field(p / "alpha.water", n) > 0.5]
               .max() for t, p in time_dirs(r.root) if t > 0)
    front = r.front()[:, 1].max() / A
    print(f"seed dam break: max Courant {max(co):.2f}, water |U| <= {umax:.2f} m/s, alpha in "
          f"[{bounds[:, 1].min():.1e}, 1 + {bounds[:, 2].max() - 1:.1e}], volume drift {drift:.1e}, "
          f"front {front:.1f} a, {r.steps()} steps")
    # maxCo 0.5 sets each step from the velocity before it; the printed Courant number is
    # that of the velocity after it: a spike at the interface would take it past 1
    assert max(co) < 1.0
    # the water's speed: a column falling 2a gains sqrt(2 g 2a) = 1.5 m/s, the surge tip runs
    # at about 2 sqrt(g 2a) = 2.1 m/s (observed 2.40 at the far wall, 1.85 with interFoam's
    # implicit step; the volume-flux form of this step gave 4.7, the unclipped one 4.1)
    assert umax < 3.0
    assert bounds[:, 1].min() >= -ROUND_OFF and bounds[:, 2].max() <= 1 + ROUND_OFF
    assert drift < 1e-6   # the closed tank's div(phi) at the pressure tolerance
    assert front > 6


def particles_into_water(root, env, preset=None):
    """The shipped particlesIntoWater scene (five SG 2.0 particles, 60 x 72 cells, real
    water and air) at maxCo 0.5 for 0.6 s with the method of `preset` (None: the
    default): the log, the Courant numbers, the fields at the write times, and the
    particles' heights at 0.6 s."""
    case = clone_case("particlesIntoWater", root)
    if preset:
        apply_preset(preset, case, env)
    deck = case / "DEM/in.liggghts"
    deck.write_text(re.sub(r"^variable\s+sg index .*$", "variable        sg index 2.0", deck.read_text(), flags=re.M))
    for entry, value in (("endTime", "0.6"), ("maxCo", "0.5"), ("maxAlphaCo", "0.5")):
        subprocess.run(["foamDictionary", "-entry", entry, "-set", value, "system/controlDict"], cwd=case,
                       env=env, check=True, capture_output=True)
    subprocess.run(["cp", "-r", "0.orig", "0"], cwd=case, check=True)
    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, env=env, check=True, capture_output=True)
    proc = subprocess.run(["interIbDemFoam"], cwd=case, env=env, capture_output=True, text=True,
                          timeout=900)
    log = proc.stdout + proc.stderr
    assert proc.returncode == 0, log[-3000:]
    n = 60 * 72
    fields = [(t, read_internal_field(p / "alpha.water", n), read_internal_field(p / "U", n))
              for t, p in time_dirs(case) if (p / "U").is_file()]
    assert fields[-1][0] == pytest.approx(0.6)
    rows = [l.split(",") for l in (case / "postProcessing/particles.csv").read_text().splitlines()]
    head = rows[0]
    last = [r for r in rows[1:] if float(r[head.index("time")]) == pytest.approx(0.6)]
    ys = [float(r[head.index("y")]) for r in last]
    return log, courants(log), fields, ys


def volume_drift(fields):
    vol = np.array([a.sum() for _, a, _ in fields])
    return float(np.max(np.abs(vol / vol[0] - 1)))


def test_seed_particles_into_water_is_stable(tmp_path, foam_env):
    """particlesIntoWater with the seed's method: the particles fall through the surface
    and sink to the floor; the flow stays bounded, and the water's volume changes less
    than with the default method on the same run (about 70 s for both)."""
    log, co, fields, ys = particles_into_water(tmp_path / "seed", foam_env, "seed")
    assert not re.search(r"\bnan\b", log, re.I)
    drift = volume_drift(fields)
    amin = min(a.min() for _, a, _ in fields)
    amax = max(a.max() for _, a, _ in fields)
    umax = max(np.linalg.norm(u, axis=1)[a > 0.5].max() for _, a, u in fields)
    default_drift = volume_drift(particles_into_water(tmp_path / "default", foam_env)[2])
    print(f"seed particlesIntoWater SG 2.0: max Courant {max(co):.2f}, water |U| <= {umax:.2f} m/s, alpha in "
          f"[{amin:.1e}, 1 + {amax - 1:.1e}], water volume drift {drift:.1e} (default method "
          f"{default_drift:.1e}), centres at 0.6 s {min(ys):.3f}-{max(ys):.3f} m")
    assert max(co) < 1.0
    # the water's speed: the particles fall 3-8 cm to the surface (at most 1.25 m/s) and
    # splash (observed 1.48 m/s; 1.55 with the default method, the same run otherwise)
    assert umax < 2.0
    assert amin >= -ROUND_OFF and amax <= 1 + ROUND_OFF
    # the tank is open at the top to air only, so the water volume changes only by the
    # pressure tolerance and the forcing of the particles crossing the surface, which
    # follows their paths (observed 3.0e-7, 4.5e-5 once the buoyancy was scaled to each
    # particle's volume, 1.2e-4 once the buoyancy gave no torque): the conservative
    # method keeps it better than MULES, the default, on the same run (3.2e-4 before)
    assert drift < default_drift
    assert drift < 1e-3
    # all five sank through the water (0.12 m deep) to the floor: centres at R = 0.01 m
    # (observed 0.010-0.013 m)
    assert len(ys) == 5 and max(ys) < 0.02
