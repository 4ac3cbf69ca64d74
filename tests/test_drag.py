"""The fixed sphere of `ekijoka bench-drag`, coarse: the drag coefficient at Re = 10."""
from ekijoka.bench.drag import run_drag, schiller_naumann


def test_fixed_sphere_drag_at_re_10(tmp_path, foam_env):
    """d/h = 4, 15 convective times: C_D above the unbounded Schiller-Naumann value (the
    channel's blockage d/W = 1/6 raises it) by less than 15 % (README: +9.3 %)."""
    r = run_drag(tmp_path / "drag", re=10.0, res=4, env=foam_env)
    print("C_D", r.cd, "Schiller-Naumann", schiller_naumann(10.0), "error", r.error_sn)
    assert 0 < r.error_sn < 0.15, r
