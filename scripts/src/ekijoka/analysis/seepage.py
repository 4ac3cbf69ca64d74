"""Upward seepage through a free bed of grains (upwardSeepage, upwardSeepage2D): what a
finished run means.

The fluid side comes from the run's function objects, written every step:
postProcessing/inletFlux (sum(phi) on the inlet: the superficial velocity is -sum/A, A the
inlet's area as the function object prints it), inletPressure and outletPressure
(areaAverage(p), kinematic and without the hydrostatic part, so rho (p_in - p_out) is the
seepage pressure drop). The grains come from the deck's dump (DEM/positions.dump: id,
x, y, z, radius) and postProcessing/particles.csv (density).

The references (all textbook forms; the citations are the papers):
- the buoyant weight per area W'/A = sum((rho_s - rho_f) V g)/A, V the volume the fluid
  sees (a sphere; in 2D the disk of fluidRadiusRatio c times the radius, one cell thick),
  which the pressure drop of a fluidized bed carries (a momentum balance);
- the critical (quicksand) gradient i_c = (G_s - 1)(1 - n) (Terzaghi);
- Kozeny-Carman (Carman 1937): dp/L = 180 mu (1 - n)^2 U / (n^3 d^2);
- Ergun (1952): dp/L = 150 mu (1 - n)^2 U / (n^3 d^2) + 1.75 (1 - n) rho U^2 / (n^3 d);
- Wen & Yu (1966): Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7;
- Richardson & Zaki (1954): U / u_t = n^N, N = 4.65 (Re_t < 0.2), 4.4 Re_t^-0.03 (0.2-1),
  4.4 Re_t^-0.1 (1-500), 2.4 above, u_t by Schiller & Naumann (1933);
- 2D (disks across the flow): Gebart (1992), a hexagonal array of cylinders of radius a,
  K = 16/(9 pi sqrt 6) (sqrt(phi_max/phi) - 1)^(5/2) a^2, phi_max = pi/(2 sqrt 3)."""
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..readers.dump import closest_approach, read_dump
from .._errors import EkijokaError
from ..readers.particles import read_particles

G = 9.81
COLUMNS = ("time", "U_superficial", "dp", "dp_over_weight", "bed_height", "porosity", "floor_share", "lid_share")
# Goals of issue 12, item 3 (relative)
GOAL_PLATEAU, GOAL_ONSET, GOAL_UMF, GOAL_OVERLAP = 0.02, 0.05, 0.15, 0.05


def read_function_object(case: Path, name: str):
    """(times, values, header lines) of postProcessing/NAME/*/surfaceFieldValue.dat, the
    files of a resumed run joined (a later start replaces the rows after it)."""
    root = case / "postProcessing" / name
    files = sorted(root.glob("*/surfaceFieldValue.dat"), key=lambda p: float(p.parent.name))
    if not files:
        raise EkijokaError(f"{root}: no surfaceFieldValue.dat; the case's controlDict needs the "
                           f"function object {name} (see openfoam-cases/upwardSeepage)")
    t, v, header = np.empty(0), np.empty(0), []
    for f in files:
        text = f.read_text().splitlines()
        header = header or [line for line in text if line.startswith("#")]
        rows = [line.split() for line in text if line.strip() and not line.startswith("#")]
        data = np.array([[float(r[0]), float(r[1])] for r in rows]) if rows else np.empty((0, 2))
        keep = t <= float(f.parent.name) + 1e-12      # a resumed run writes after its start
        t, v = np.concatenate([t[keep], data[:, 0]]), np.concatenate([v[keep], data[:, 1]])
    return t, v, header


def read_wall_loads(case: Path):
    """(DEM steps, floor load, lid load [N]) from DEM/wallLoads.dat, the deck's time means
    of its walls' contact loads on the grains over each dump interval (fix ave/time: the
    floor's along -g, the lid's negative), or None for a deck that does not write it."""
    path = case / "DEM/wallLoads.dat"
    if not path.is_file():
        return None
    rows = [line.split() for line in path.read_text().splitlines() if line.strip() and not line.startswith("#")]
    try:
        data = np.array([[float(v) for v in r[:3]] for r in rows]) if rows else np.empty((0, 3))
    except (ValueError, IndexError):
        raise EkijokaError(f"{path}: expected rows 'step floor lid' (the deck's fix wallLoads)") from None
    return data[:, 0], data[:, 1], data[:, 2]


def header_value(header, key):
    for line in header:
        m = re.match(rf"#\s*{key}\s*:\s*(\S+)", line)
        if m:
            return float(m.group(1))
    raise EkijokaError(f"surfaceFieldValue.dat: no '# {key} :' line in its header")


def deck_timestep(deck: Path) -> float:
    for line in deck.read_text().splitlines():
        m = re.match(r"\s*timestep\s+(\S+)", line)
        if m:
            return float(m.group(1))
    raise EkijokaError(f"{deck}: no timestep line (the dump's steps need it)")


@dataclass
class Column:
    """The set-up of a seepage run, read from its files."""

    nu: float
    rho: float
    up: int             # the axis against gravity
    g_sign: float       # the sign of gravity along it (-1: up is +)
    two_d: bool
    c: float            # fluidRadiusRatio (2D)
    area: float         # the inlet's area [m^2] (2D: width x thickness)
    thickness: float    # 2D: the mesh's thickness [m]
    length: float = 0.0  # the liquid column from inlet to outlet [m] (the mesh along up)


def read_column(case: Path) -> Column:
    from foamlib import FoamFile

    try:
        scene = FoamFile(case / "constant/sceneProperties")
        transport = FoamFile(case / "constant/transportProperties")
        dem = FoamFile(case / "constant/demProperties")
        gravity = np.asarray(scene["gravity"], dtype=float)
        nu, rho = float(transport["nu"]), float(transport["rho"])
        ib = dem["immersedBoundary"] if "immersedBoundary" in dem else {}
        c = float(ib["fluidRadiusRatio"]) if "fluidRadiusRatio" in ib else 1.0
    except (FileNotFoundError, KeyError) as err:
        raise EkijokaError(f"{case}: not a single-phase seepage case ({err}); run it from its "
                           "folder (openfoam-cases/upwardSeepage)") from None
    up = int(np.argmax(np.abs(gravity)))
    g_sign = float(np.sign(gravity[up]))
    boundary = (case / "constant/polyMesh/boundary")
    two_d = boundary.is_file() and any(p.get("type") == "empty" for _, p in FoamFile(boundary)[None])
    area = header_value(read_function_object(case, "inletFlux")[2], "Area")
    thickness, length = 0.0, 0.0
    points = case / "constant/polyMesh/points"
    if points.is_file():
        pts = np.asarray(FoamFile(points)[None], dtype=float)
        length = float(pts[:, up].max() - pts[:, up].min())
        if two_d:
            thickness = float(pts[:, 2].max() - pts[:, 2].min())
    return Column(nu, rho, up, g_sign, two_d, c if two_d else 1.0, area, thickness, length)


def grain_volume_seen(col: Column, radius):
    """The volume of each grain as the fluid sees it (2D: the disk of radius cR)."""
    if col.two_d:
        return math.pi * (col.c * radius) ** 2 * col.thickness
    return 4.0 / 3.0 * math.pi * radius ** 3


def schiller_naumann_terminal(d, rho_s, rho_f, nu):
    """Terminal speed of one sphere (Schiller & Naumann 1933 drag), by fixed point."""
    u = (rho_s - rho_f) * G * d ** 2 / (18 * rho_f * nu)
    for _ in range(200):
        re_ = u * d / nu
        cd = 24 / re_ * (1 + 0.15 * re_ ** 0.687)
        u_new = math.sqrt(4 / 3 * G * d * (rho_s - rho_f) / rho_f / cd)
        if abs(u_new - u) < 1e-12 * u:
            break
        u = 0.5 * (u + u_new)
    return u


def richardson_zaki_exponent(re_t):
    if re_t < 0.2:
        return 4.65
    if re_t < 1:
        return 4.4 * re_t ** -0.03
    if re_t < 500:
        return 4.4 * re_t ** -0.1
    return 2.4


def ergun_dp_per_length(u, n, d, mu, rho):
    return 150 * mu * (1 - n) ** 2 * u / (n ** 3 * d ** 2) + 1.75 * (1 - n) * rho * u ** 2 / (n ** 3 * d)


def ergun_umf(n, d, mu, rho, rho_s):
    """Where Ergun's pressure drop equals the buoyant weight (rho_s - rho) g (1 - n) per
    length of bed: the positive root of a quadratic."""
    a = 1.75 * (1 - n) * rho / (n ** 3 * d)
    b = 150 * mu * (1 - n) ** 2 / (n ** 3 * d ** 2)
    c = -(rho_s - rho) * G * (1 - n)
    return (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)


def kozeny_carman_permeability(n, d):
    return n ** 3 * d ** 2 / (180 * (1 - n) ** 2)


def gebart_hexagonal_permeability(phi, a):
    """Gebart (1992): flow across a hexagonal array of cylinders of radius a at solid
    fraction phi."""
    phi_max = math.pi / (2 * math.sqrt(3))
    return 16 / (9 * math.pi * math.sqrt(6)) * max(math.sqrt(phi_max / phi) - 1, 0) ** 2.5 * a ** 2


def measure(case):
    """The run's series: the fluid's every step (t_f, u_s, dp), the bed's at every dump
    frame (times, heights, porosity), the buoyant weight per area and the frames."""
    case = Path(case)
    col = read_column(case)
    t_q, q, _ = read_function_object(case, "inletFlux")
    t_p, p_in, _ = read_function_object(case, "inletPressure")
    t_o, p_out, _ = read_function_object(case, "outletPressure")
    n = min(len(t_q), len(t_p))
    t_f, u_s = t_q[:n], -q[:n] / col.area
    dp = col.rho * (p_in[:n] - np.interp(t_f, t_o, p_out))
    frames = read_dump(case / "DEM/positions.dump")
    dt_dem = deck_timestep(case / "DEM/in.liggghts")
    hist = read_particles(case / "postProcessing/particles.csv")
    rho_s = float(np.median(hist["density"]))
    first = frames[0]
    radius = first["radius"]
    d = float(2 * radius.mean())
    v_seen = grain_volume_seen(col, radius)
    weight = float(((rho_s - col.rho) * v_seen * G).sum() / col.area)   # W'/A [Pa]
    axis = "xyz"[col.up]
    # floor: the lowest grain bottom of the run (the DEM floor, less an overlap of um)
    floor = min(float((f[axis] - f["radius"]).min()) for f in frames)
    solid_area = v_seen.sum() / col.area       # solid volume per area [m]
    times, heights = [], []
    for f in frames:
        times.append(f.step * dt_dem)
        # a bed of uniform solid fraction from the floor up has its centroid at half height
        w = grain_volume_seen(col, f["radius"])
        heights.append(2 * (float((w * f[axis]).sum() / w.sum()) - floor))
    times, heights = np.array(times), np.array(heights)
    # the walls' loads as shares of the buoyant weight of the spheres LIGGGHTS moves (in 2D the
    # fluid's load on a sphere is the disk's times m_sphere/m_disk, so the floor's share of that
    # weight is the share of W' the pressure drop misses)
    weight_spheres = float(((rho_s - col.rho) * 4.0 / 3.0 * math.pi * radius ** 3 * G).sum())
    walls = read_wall_loads(case)
    if walls is not None:
        walls = (walls[0] * dt_dem, walls[1] / weight_spheres, walls[2] / weight_spheres)
    info = dict(col=col, d=d, rho_s=rho_s, weight=weight, floor=floor, box_top=float(first.hi[col.up]),
                walls=walls,
                n_grains=len(radius), times=times, heights=heights, porosity=1 - solid_area / heights,
                t_f=t_f, u_s=u_s, dp=dp, frames=frames, hist=hist)
    info.update(grains_kept(info))
    return info


def grains_kept(info):
    """The largest overlap of two grains over the frames (fraction of d, when, which) and
    the grains lost: missing from a later frame or outside the box along the vertical."""
    frames, col = info["frames"], info["col"]
    overlaps = [closest_approach(f) for f in frames]
    k = int(np.argmax([o[0] for o in overlaps]))
    ids0 = set(frames[0]["id"].astype(int))
    lost = max(len(ids0 - set(f["id"].astype(int))) for f in frames)
    axis = "xyz"[col.up]
    outside = max(int(((f[axis] - f["radius"] < f.lo[col.up]) | (f[axis] + f["radius"] > f.hi[col.up])).sum())
                  for f in frames)
    hist = info["hist"]
    return dict(overlap=overlaps[k][0], overlap_ids=overlaps[k][1], overlap_time=float(info["times"][k]),
                lost=lost + outside,
                csv_grains=(len(np.unique(hist["id"][hist["time"] == hist.times[0]])),
                            len(np.unique(hist["id"][hist["time"] == hist.times[-1]]))))


def analyse(case):
    """The seepage table (a row per dump frame, COLUMNS) and the numbers of the goals."""
    info = measure(case)
    t_f, u_s, dp, times = info["t_f"], info["u_s"], info["dp"], info["times"]
    # fluid rows averaged over the interval up to each frame (a box filter of one dump
    # interval: the frame's own step alone carries the bed's jitter)
    rows = []
    for k, t in enumerate(times):
        t0 = times[k - 1] if k else t - 1e-9
        sel = (t_f > t0) & (t_f <= t + 1e-9)
        if not sel.any():
            continue
        floor_share = lid_share = math.nan
        if info["walls"] is not None:
            tw, fw, lw = info["walls"]
            j = int(np.argmin(np.abs(tw - t))) if len(tw) else -1
            if j >= 0 and abs(tw[j] - t) < 1e-6:
                floor_share, lid_share = float(fw[j]), float(-lw[j])
        rows.append((t, u_s[sel].mean(), dp[sel].mean(), dp[sel].mean() / info["weight"], info["heights"][k],
                     info["porosity"][k], floor_share, lid_share))
    table = np.array(rows)
    info.update(goals(table, info))
    info.update(load_balance(info))
    return table, info


def load_balance(info):
    """The grains' side of the momentum balance at the write times (particles.csv: the
    fluid's load on each grain, buoyancy included, at one step): the drag the grains get,
    sum(F_up - rho V g), against the pressure drop's rho dp A, and the share of the bed's
    weight sum(m g) that the loads leave to the floor and the grains' inertia. Means over
    the packed rows (0.25 U_mf < U < 0.9 U_mf) and the fluidized ones (U > 1.3 U_mf). In 2D the
    loads are the spheres' (scaled by V_sphere / V_seen): divided back."""
    col, hist = info["col"], info["hist"]
    rho = col.rho
    out = {}
    rows = {"packed": [], "fluidized": []}
    for t in hist.times:
        p = hist.at(t)
        k = int(np.argmin(np.abs(info["t_f"] - t)))
        u = info["u_s"][k]
        kind = ("packed" if 0.25 * info["u_mf"] < u < 0.9 * info["u_mf"] else
                "fluidized" if u > 1.3 * info["u_mf"] else None)
        if kind is None or abs(info["t_f"][k] - t) > 1e-6:
            continue
        v_sphere = 4.0 / 3.0 * math.pi * p["radius"] ** 3
        scale = v_sphere / grain_volume_seen(col, p["radius"])
        f_up = -col.g_sign * p["f" + "xyz"[col.up]]     # the load along -g
        drag = ((f_up - rho * v_sphere * G) / scale).sum()
        weight = (p["density"] * v_sphere * G).sum()
        rows[kind].append((drag / (info["dp"][k] * col.area), 1 - f_up.sum() / weight))
    for kind, r in rows.items():
        if r:
            r = np.array(r)
            out[f"drag_ratio_{kind}"] = float(r[:, 0].mean())
            out[f"left_{kind}"] = float(r[:, 1].mean())
            out[f"n_{kind}"] = len(r)
    return out


def goals(table, info):
    col, d, rho_s, weight = info["col"], info["d"], info["rho_s"], info["weight"]
    mu, rho = col.nu * col.rho, col.rho
    t, u, dp = table[:, 0], table[:, 1], table[:, 2]
    u_max = u.max()
    if u_max <= 0:
        raise EkijokaError("the inlet velocity is never above 0: no seepage to analyse")
    ramp = np.nonzero(u > 1e-3 * u_max)[0]
    k0 = ramp[0]
    t_ramp = t[k0]
    height0, n0 = table[k0, 4], table[k0, 5]                 # the settled, packed bed
    # Darcy: dp = k U through the origin over the packed rows (up to 60 % of W'/A)
    darcy = ramp[dp[ramp] < 0.6 * weight]
    if len(darcy) < 3:
        raise EkijokaError("fewer than 3 rows below 60 % of the bed's weight: ramp more slowly")
    slope = float((u[darcy] * dp[darcy]).sum() / (u[darcy] ** 2).sum())
    # the plateau: the rows well past the first estimate of the onset
    u_on0 = weight / slope
    fluid = ramp[u[ramp] > 1.3 * u_on0]
    if len(fluid) < 3:
        raise EkijokaError(f"the flow never reaches 1.3 times the Darcy onset ({u_on0:.3g} m/s): "
                           "ramp to a higher velocity")
    plateau = float(dp[fluid].mean())
    plateau_sd = float(dp[fluid].std())
    u_mf = plateau / slope
    # the plateau by parts: just past the onset (U_mf to 1.15 U_mf) and the last velocity
    # held (its rows from 0.2 s after it is reached)
    just = ramp[(u[ramp] > u_mf) & (u[ramp] < 1.15 * u_mf)]
    hold = np.nonzero((np.abs(u - u[-1]) < 1e-3 * abs(u[-1])))[0]
    hold = hold[t[hold] >= t[hold[0]] + 0.2] if len(hold) else hold
    k_mf = int(np.argmin(np.abs(np.where(t >= t_ramp, u, np.inf) - u_mf)))
    height_mf, n_mf = table[k_mf, 4], table[k_mf, 5]
    g_s = rho_s / rho
    i_onset = plateau / (rho * G * height_mf)
    i_c = (g_s - 1) * (1 - n_mf)
    out = dict(t_ramp=t_ramp, height0=height0, n0=n0, darcy_slope=slope, plateau=plateau,
               plateau_onset=float(dp[just].mean()) if len(just) else math.nan,
               plateau_hold=float(dp[hold].mean()) if len(hold) else math.nan,
               u_hold=float(u[-1]), t_hold=float(t[hold[0]]) if len(hold) else math.nan,
               plateau_sd=plateau_sd, n_plateau=len(fluid), u_mf=u_mf, height_mf=height_mf, n_mf=n_mf,
               i_onset=i_onset, i_c=i_c, k_darcy=mu * height0 / slope,
               re_mf=u_mf * d / col.nu)
    # the pressure that accelerates the liquid column while the inflow ramps (rho L dU/dt:
    # the superficial velocity is the same through every section), as a share of W'/A
    accel = rho * col.length * np.gradient(u, t) / weight if len(t) > 1 else np.zeros_like(t)
    out["accel_plateau"] = float(accel[fluid].mean())
    # the walls' shares of W' over the same rows (DEM/wallLoads.dat; nan without it)
    floor_share, lid_share = table[:, 6], table[:, 7]
    for name, sel in (("plateau", fluid), ("onset", just), ("hold", hold)):
        ok = sel[np.isfinite(floor_share[sel])] if len(sel) else sel
        out[f"floor_{name}"] = float(floor_share[ok].mean()) if len(ok) else math.nan
        out[f"lid_{name}"] = float(lid_share[ok].mean()) if len(ok) else math.nan
    ar = rho * (rho_s - rho) * G * d ** 3 / mu ** 2
    out["u_mf_wen_yu"] = (math.sqrt(33.7 ** 2 + 0.0408 * ar) - 33.7) * mu / (rho * d)
    if col.two_d:
        phi = 1 - n_mf
        out["k_ref"] = gebart_hexagonal_permeability(1 - n0, col.c * d / 2)
        out["k_ref_name"] = "Gebart, hexagonal"
        k_mf_ref = gebart_hexagonal_permeability(phi, col.c * d / 2)
        out["u_mf_ref"] = k_mf_ref * (rho_s - rho) * G * phi / mu
        out["u_mf_ref_name"] = "Darcy with Gebart (hexagonal)"
    else:
        out["k_ref"] = kozeny_carman_permeability(n0, d)
        out["k_ref_name"] = "Kozeny-Carman"
        out["u_mf_ref"] = ergun_umf(n_mf, d, mu, rho, rho_s)
        out["u_mf_ref_name"] = "Ergun"
        u_t = schiller_naumann_terminal(d, rho_s, rho, col.nu)
        expo = richardson_zaki_exponent(u_t * d / col.nu)
        # the expanded bed: the rows of the last velocity held (within 1 %) for 0.3 s or more
        last = np.nonzero(np.abs(u - u[-1]) < 0.01 * abs(u[-1]))[0]
        held = last[t[last] >= t[last[0]] + 0.3] if len(last) else last
        if u[-1] > 1.3 * u_mf and len(held) >= 3:
            out["expansion"] = dict(u=float(u[held].mean()), n=float(table[held, 5].mean()),
                                    n_sd=float(table[held, 5].std()),
                                    n_rz=float((u[held].mean() / u_t) ** (1 / expo)),
                                    u_t=u_t, exponent=expo, t0=float(t[held[0]]))
    return out


def summary(info):
    """The goal table (Markdown) and a few lines of context."""
    col, d = info["col"], info["d"]

    def row(name, measured, ref, goal):
        err = measured / ref - 1
        met = "yes" if goal is not None and abs(err) <= goal else ("no" if goal is not None else "")
        g = f"{100 * goal:.0f} %" if goal is not None else ""
        return f"| {name} | {measured:.4g} | {ref:.4g} | {100 * err:+.1f} % | {g} | {met} |"

    i = info
    lines = [
        f"{i['n_grains']} grains, d = {d * 1e3:g} mm, rho_s = {i['rho_s']:g} kg/m^3, liquid nu = "
        f"{col.nu:g} m^2/s, rho = {col.rho:g} kg/m^3, {'2D (disks of ' + str(col.c) + ' R)' if col.two_d else '3D'}, "
        f"cross-section {col.area * 1e6:.4g} mm^2.",
        f"Packed bed at the start of the ramp (t = {i['t_ramp']:.3g} s): height {i['height0'] * 1e3:.3f} mm, "
        f"porosity {i['n0']:.4f}; at the onset: height {i['height_mf'] * 1e3:.3f} mm, porosity {i['n_mf']:.4f}.",
        f"Darcy fit (rows below 60 % of W'/A): dp = {i['darcy_slope']:.5g} Pa s/m x U, permeability "
        f"K = mu L / slope = {i['k_darcy']:.4g} m^2 ({i['k_ref_name']}: {i['k_ref']:.4g} m^2, "
        f"{100 * (i['k_darcy'] / i['k_ref'] - 1):+.1f} %).",
        f"Plateau: mean of {i['n_plateau']} rows with U > 1.3 U_mf, standard deviation "
        f"{i['plateau_sd']:.3g} Pa ({100 * i['plateau_sd'] / i['weight']:.2f} % of W'/A); by parts: "
        f"{100 * (i['plateau_onset'] / i['weight'] - 1):+.2f} % of W'/A from U_mf to 1.15 U_mf, "
        f"{100 * (i['plateau_hold'] / i['weight'] - 1):+.2f} % at {i['u_hold'] * 1e3:.3g} mm/s held "
        f"(from t = {i['t_hold']:.3g} s); "
        f"Re_mf = {i['re_mf']:.3g}; Wen & Yu's U_mf = {i['u_mf_wen_yu'] * 1e3:.3f} mm/s.",
        "",
        "| quantity | measured | reference | error | goal | met |",
        "|---|---|---|---|---|---|",
        row("plateau dp [Pa] vs W'/A", i["plateau"], i["weight"], GOAL_PLATEAU),
        row("onset gradient i vs i_c = (G_s - 1)(1 - n)", i["i_onset"], i["i_c"], GOAL_ONSET),
        row(f"U_mf [mm/s] vs {i['u_mf_ref_name']}", i["u_mf"] * 1e3, i["u_mf_ref"] * 1e3, GOAL_UMF),
    ]
    if "expansion" in i:
        e = i["expansion"]
        lines.append(row(f"porosity at U = {e['u'] * 1e3:.3g} mm/s vs Richardson-Zaki", e["n"], e["n_rz"], None))
    elif col.two_d:
        lines.append("| expansion vs Richardson-Zaki | n/a (2D: disks) | | | | |")
    else:
        lines.append("| expansion vs Richardson-Zaki | not measured (no velocity held above 1.3 U_mf) | | | | |")
    ov = i["overlap"]
    lines += [
        f"| largest overlap [% of d] | {100 * ov:.2f} | < {100 * GOAL_OVERLAP:.0f} | | | "
        f"{'yes' if ov < GOAL_OVERLAP else 'no'} |",
        f"| grains that left the domain | {i['lost']} | 0 | | | {'yes' if i['lost'] == 0 else 'no'} |",
        "",
        "The onset gradient is the plateau in other units: at the onset i = dp/(rho g L) and "
        "i_c L = (G_s - 1)(1 - n) L = W'/(rho g A) whatever the height L, so both rows check one "
        "momentum balance.",
    ]
    for kind in ("packed", "fluidized"):
        if f"drag_ratio_{kind}" in i:
            lines.append(f"Loads on the grains ({kind}, mean of {i['n_' + kind]} write times): the drag they get, "
                         f"sum(F - rho V g), is {i['drag_ratio_' + kind]:.3f} of rho dp A; they leave "
                         f"{100 * i['left_' + kind]:.1f} % of the bed's weight sum(m g) to the floor and their "
                         "inertia.")
    if math.isfinite(i.get("floor_plateau", math.nan)):
        lines.append(f"Walls (DEM/wallLoads.dat, the deck's time means of the floor's and the lid's contact loads): the "
                     f"floor carries {100 * i['floor_plateau']:.2f} % of W' over the plateau rows "
                     f"({100 * i['floor_onset']:.2f} % from U_mf to 1.15 U_mf, {100 * i['floor_hold']:.2f} % at "
                     f"{i['u_hold'] * 1e3:.3g} mm/s held), the lid pushes down {100 * i['lid_plateau']:.2f} %; plateau + floor - lid "
                     f"= {i['plateau'] / i['weight'] + i['floor_plateau'] - i['lid_plateau']:.4f} of W'/A, of which the "
                     f"liquid column's acceleration while the inflow ramps, rho L dU/dt, is "
                     f"{100 * i['accel_plateau']:.2f} % (L = {i['col'].length * 1e3:.4g} mm); less it "
                     f"{i['plateau'] / i['weight'] + i['floor_plateau'] - i['lid_plateau'] - i['accel_plateau']:.4f} "
                     "(the rest: the grains' inertia and the liquid's).")
    if "expansion" in i:
        e = i["expansion"]
        lines.append(f"Richardson-Zaki: u_t = {e['u_t'] * 1e3:.4g} mm/s (Schiller-Naumann), exponent "
                     f"{e['exponent']:.3f}; measured porosity from t = {e['t0']:.3g} s, standard deviation "
                     f"{e['n_sd']:.4f}.")
    lines.append(f"Largest overlap at t = {i['overlap_time']:.3g} s (grains {i['overlap_ids'][0]} and "
                 f"{i['overlap_ids'][1]}); particles.csv holds {i['csv_grains'][0]} grains at the first "
                 f"write and {i['csv_grains'][1]} at the last.")
    return "\n".join(lines) + "\n"
