# SPDX-License-Identifier: MIT
"""The Python module against the C++ CLI and the C++ scene; batches, pickling, coincidences, bad input.

ctest sets ELFRIC_CLI (build/cli/elfric) and ELFRIC_SCENE_FRETTING (the C++ reference rows)."""
import math
import os
import pickle
import subprocess

import numpy as np
import pytest

import elfric

CLI = os.environ.get("ELFRIC_CLI")
STEEL = elfric.Pair.equal(210e9, 0.3)


def rel(a, b):
    return abs(a - b) / abs(b) if b != 0 else abs(a)


def cli_normal(law, params, body, option, values):
    cmd = [CLI, "normal", "--law", law, "--param", params, option, ",".join(repr(v) for v in values)]
    if body:
        cmd += ["--body", body]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.splitlines()
    assert out[0] == "zeta,Fz,a,stiffness"
    return [[float(x) if x else math.nan for x in row.split(",")] for row in out[1:]]


@pytest.fixture(scope="module")
def tables(tmp_path_factory):
    d = tmp_path_factory.mktemp("tables")
    zeta = np.linspace(0, 1e-5, 40)
    hertz = elfric.Hertz(R=0.005, pair=STEEL)
    (d / "tab.csv").write_text("zeta,Fz\n" + "".join(f"{z!r},{hertz.force(z)!r}\n" for z in zeta))
    (d / "slope.csv").write_text("x,dh\n0,0\n0.001,0.1\n")
    return d


def law_cases(tables):
    body = "E=2.1e11,nu=0.3"
    return [
        ("hertz", "R=0.005", body), ("power", "c=3,n=2.5", body), ("cone", "theta=0.1", body),
        ("flat-punch", "a=0.001", body), ("rounded-punch", "b=0.001,R=0.01", body),
        ("rounded-punch-2d", "b=0.001,R=0.01", body), ("rounded-punch-2d", "b=0.001,R=0.01,d=0.02", body),
        ("cylinder", "R=0.01", body), ("cylinder", "R=0.01,d=0.02", body),
        ("half-plane", f"file={tables / 'slope.csv'}", body),
        ("winkler", "profile=cone,theta=0.1,kz=1e12,kx=8e11", None),
        ("brush", "profile=cylinder,R=0.01,kz=1e12,kx=8e11", None),
        ("tabulated", f"file={tables / 'tab.csv'}", body),
    ]


@pytest.mark.skipif(CLI is None, reason="ELFRIC_CLI not set")
def test_every_law_against_the_cli(tables):
    """Every registered law: F_z, a and dF_z/dlambda at approaches (and at forces, inverted) equal the CLI's to 1e-15."""
    seen = set()
    for name, params, body in law_cases(tables):
        seen.add(name)
        kv = dict(p.split("=", 1) for p in params.split(","))
        law = elfric.law(name, pair=STEEL if body else None, **kv)
        forces = [0.5, 40.0, 900.0]
        rows = cli_normal(name, params, body, "--force", forces)
        for F, (_, fz, a, k) in zip(forces, rows):
            lam = law.approach(F)
            assert rel(law.force(lam), fz) <= 1e-15 and rel(law.contact_radius(lam), a) <= 1e-15
            assert rel(law.stiffness(lam), k) <= 1e-15
        if law.has_finite_approach:
            zetas = [1e-7, 3e-6]
            for z, (zc, fz, a, k) in zip(zetas, cli_normal(name, params, body, "--zeta", zetas)):
                assert zc == z and rel(law.force(z), fz) <= 1e-15 and rel(law.contact_radius(z), a) <= 1e-15
                assert rel(law.stiffness(z), k) <= 1e-15
    assert seen == set(elfric.laws), "a registered law is missing from this test"


def scene_fretting(capacity):
    """The default scene's fretting loop (docs/python.md): Fz = F(5 um), 0 -> +Q* -> -Q* -> +Q*."""
    law = elfric.Hertz(R=0.005, pair=STEEL)
    fz = law.force(5e-6)
    q_star = 0.6 * 0.3 * fz
    path = [0.0]
    for a, b in [(0, q_star), (q_star, -q_star), (-q_star, q_star)]:
        path += [a + (b - a) * i / 8 for i in range(1, 9)]
    out = elfric.TangentialLaw(law, 0.3, capacity=capacity).run_force(np.full(len(path), fz), np.array(path))
    return out, law, fz, path


@pytest.mark.skipif("ELFRIC_SCENE_FRETTING" not in os.environ, reason="reference not given")
def test_mindlin_loop_against_the_scene():
    """The fretting rows and cycle energy equal the C++ scene's to 1e-15; the energy is Mindlin-Deresiewicz's to 1e-13."""
    ref = subprocess.run([os.environ["ELFRIC_SCENE_FRETTING"]], check=True, capture_output=True, text=True).stdout
    rows = [list(map(float, l.split())) for l in ref.splitlines() if l and l[0] not in "#c"]
    energy = float(ref.split("cycle_energy")[1])
    for capacity in (None, 64):
        out, law, fz, path = scene_fretting(capacity)
        contact = elfric.TangentialLaw(law, 0.3, capacity=capacity).contact()
        xi = [contact.step_force(fz, f).xi for f in path]
        for i, (x, fx, w) in enumerate(rows):
            assert rel(xi[i + 1], x) <= 1e-15 and rel(out["Fx"][i + 1], fx) <= 1e-15
            assert rel(out["dissipation"][i + 1], w) <= 1e-15
        cycle = out["dissipation"][-1] - out["dissipation"][8]
        assert rel(cycle, energy) <= 1e-15
        a, q = law.contact_radius(5e-6), 0.6
        # Mindlin & Deresiewicz 1953
        mindlin = 9 * 0.09 * fz**2 / (10 * a * STEEL.G_star) * (1 - (1 - q) ** (5 / 3) - 5 * q / 6 * (1 + (1 - q) ** (2 / 3)))
        assert rel(cycle, mindlin) <= 1e-13


def coincidence_path():
    """Load, then a tangential cycle back exactly to its turning point, a zero step, a load back to an earlier level."""
    z = [2e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6, 1.5e-6, 2e-6, 2e-6]
    x = [0, 1e-7, -1e-7, 1e-7, 1e-7, 0.5e-7, 1e-7, 1e-7, 1e-7, 1e-7]
    return np.array(z), np.array(x)


def test_coincidences():
    """run() equals step-by-step bit for bit; the cycle closes at its turning point; a zero step changes nothing."""
    law = elfric.Hertz(R=0.005, pair=STEEL)
    tl = elfric.TangentialLaw(law, 0.3)
    z, x = coincidence_path()
    out = tl.run(z, x)
    c = tl.contact()
    for i in range(len(z)):
        c.step(z[i], x[i])
        assert c.Fx == out["Fx"][i] and c.dissipation == out["dissipation"][i] and c.bands == out["bands"][i]
        assert c.Fz == out["Fz"][i]
    assert rel(out["Fx"][3], out["Fx"][1]) <= 1e-14  # back exactly to the turning point (Masing)
    assert out["bands"][3] == out["bands"][1]
    assert out["Fx"][4] == out["Fx"][3] and out["dissipation"][4] == out["dissipation"][3]  # zero step
    assert rel(out["Fx"][6], out["Fx"][4]) <= 1e-14  # an inner cycle closes too
    assert out["Fx"][9] == out["Fx"][8]  # a zero step after a load back to an earlier level
    assert 0 < out["stick"][1] < 1 and out["stick"][0] == 1


def test_batch_equals_single_steps():
    """A batch of 30 contacts stepped by arrays gives each contact's single-step state bit for bit."""
    law = elfric.law("rounded-punch", b=0.001, R=0.01, pair=STEEL)
    for capacity in (None, 4):
        tl = elfric.TangentialLaw(law, 0.3, capacity=capacity)
        n, rng = 30, np.random.default_rng(5)
        batch, singles = tl.batch(n), [tl.contact() for _ in range(n)]
        zeta = np.full(n, 1e-6)
        xi = np.zeros(n)
        for t in range(40):
            zeta = np.maximum(0, zeta + rng.uniform(-3e-7, 4e-7, n))
            xi = xi + rng.uniform(-2e-7, 2e-7, n)
            fx = batch.step(zeta, xi)
            for i in range(n):
                singles[i].step(zeta[i], xi[i])
                assert fx[i] == singles[i].Fx
        for i in range(n):
            assert pickle.dumps(batch[i]) == pickle.dumps(singles[i])


def test_pickling_and_copy():
    """A pickled contact (and a copy) continues exactly as the original."""
    law = elfric.Hertz(R=0.005, pair=STEEL)
    for capacity in (None, 8):
        tl = elfric.TangentialLaw(law, 0.3, capacity=capacity, merge_tolerance=0.01)
        c = tl.contact()
        z, x = coincidence_path()
        c.run(z, x)
        back, twin = pickle.loads(pickle.dumps(c)), c.copy()
        for k in (c, back, twin):
            k.step(2.5e-6, -1e-7)
        assert back.Fx == c.Fx == twin.Fx and back.dissipation == c.dissipation and back.bands == c.bands
        assert back.error_bound == c.error_bound
        assert np.array_equal(back.traction(np.linspace(0, 1e-4, 7)), c.traction(np.linspace(0, 1e-4, 7)))
        assert pickle.loads(pickle.dumps(tl)).capacity == capacity
    assert pickle.loads(pickle.dumps(law)).force(1e-6) == law.force(1e-6)


def test_tractions_on_arrays():
    """q(x) on an ndarray equals q at each float; q vanishes outside the contact; slip and stiffness are reported."""
    law = elfric.law("rounded-punch", b=0.001, R=0.01, pair=STEEL)
    c = elfric.TangentialLaw(law, 0.3).contact().step(2e-6, 0).step(2e-6, 5e-7)
    x = np.linspace(0, 1.5 * law.contact_radius(2e-6), 50)
    q = c.traction(x)
    assert q.shape == x.shape and all(q[i] == c.traction(float(x[i])) for i in range(len(x)))
    assert q[-1] == 0 and c.slip["c"] < c.slip["a"] and c.slip["direction"] == 1
    assert c.stiffness["dFx_dxi_forward"] > 0


def test_bad_input():
    """Bad parameters raise ValueError with the C++ message; sliding under force control raises ModelError."""
    with pytest.raises(ValueError, match=r"hertz: radius R = -1, but must be finite and > 0"):
        elfric.Hertz(R=-1, pair=STEEL)
    with pytest.raises(ValueError, match="is missing"):
        elfric.Hertz(pair=STEEL)
    with pytest.raises(ValueError, match="needs the bodies"):
        elfric.Hertz(R=1)
    with pytest.raises(ValueError, match="not a known law"):
        elfric.law("nope")
    with pytest.raises(ValueError, match=r"material: nu = 0.7"):
        elfric.Pair.equal(2e11, 0.7)
    law = elfric.Hertz(R=1, pair=STEEL)
    with pytest.raises(ValueError, match="friction coefficient f = -1"):
        elfric.TangentialLaw(law, -1)
    with pytest.raises(ValueError, match="capacity = 5"):
        elfric.TangentialLaw(law, 0.3, capacity=5)
    with pytest.raises(ValueError, match="kappa = 0"):
        elfric.TangentialLaw(law, 0.3, kappa=0)
    tl = elfric.TangentialLaw(law, 0.3)
    c = tl.contact().step_force(1.0, 0.0)
    with pytest.raises(elfric.ModelError, match="the contact slides"):
        c.step_force(1.0, 0.5)
    assert c.Fx == 0
    with pytest.raises(ValueError, match="zeta = nan"):
        c.step(math.nan, 0)
    with pytest.raises(ValueError, match="one length"):
        tl.run(np.zeros(3), np.zeros(2))
    with pytest.raises(elfric.ModelError, match="step 1"):
        tl.run_force(np.ones(2), np.array([0.0, 0.4]))
    with pytest.raises(ValueError, match="no finite approach"):
        elfric.TangentialLaw(elfric.Cylinder(R=1, pair=STEEL), 0.3).contact().step(1e-3, 0)


def test_force_path_replays():
    """run_force reports the zeta, xi each vertex reached; run() along them gives the same Fx (1e-12 f Fz)."""
    out, law, fz, path = scene_fretting(None)
    replay = elfric.TangentialLaw(law, 0.3).run(out["zeta"], out["xi"])
    assert np.all(out["zeta"] == law.approach(fz))
    assert np.max(np.abs(replay["Fx"] - np.array(path))) <= 1e-12 * 0.3 * fz
    assert np.max(np.abs(replay["Fx"] - out["Fx"])) <= 1e-12 * 0.3 * fz


def test_tables_as_arrays():
    """Law.table and TangentialLaw.table: ndarrays at the nodes equal to the law and to stepping a contact."""
    law = elfric.Hertz(R=0.005, pair=STEEL)
    zeta = np.linspace(1e-6, 5e-6, 5)
    normal = law.table(zeta)
    assert np.all(normal["zeta"] == zeta) and np.all(normal["Fz"] == law.force(zeta))
    assert normal["Fz_error"]["relative"] > 0
    tl = elfric.TangentialLaw(law, 0.3)
    xi = np.linspace(-4e-7, 4e-7, 9)
    for turning in ([], [4e-7]):
        t = tl.table(zeta, xi, turning=turning)
        assert t["Fx"].shape == (5, 9) and t["c"].shape == (5, 9)
        for i, z in enumerate(zeta):
            for j, x in enumerate(xi):
                c = tl.contact().step(z, 0.0)  # normal to zeta, then xi through the turning points to x
                for tp in turning:
                    c.step(z, tp)
                c.step(z, x)
                assert rel(t["Fx"][i, j], c.Fx) <= 1e-12 or abs(t["Fx"][i, j] - c.Fx) <= 1e-12 * 0.3 * c.Fz
    refined = tl.table(zeta, xi, target_error=1e-3)
    assert refined["Fx_error"]["relative"] <= 1e-3 and refined["Fx"].shape[1] >= 9
    with pytest.raises(ValueError, match="zeta: node"):
        tl.table(np.array([2e-6, 1e-6]), xi)
    with pytest.raises(ValueError, match="no finite approach"):
        elfric.TangentialLaw(elfric.Cylinder(R=1, pair=STEEL), 0.3).table(zeta, xi)


def test_vector_contact():
    """Two components: the scalar engine's digits along x; Coulomb and D >= 0 on an orbit;
    a twist of the pair rotates the forces and keeps the dissipation; bad input refused."""
    law = elfric.Hertz(R=0.005, pair=STEEL)
    f, z0 = 0.3, 1e-6
    delta = f * law_kappa(law) * z0
    rng = np.random.default_rng(7)
    z = z0 * (1 + 0.3 * np.cumsum(rng.normal(0, 0.1, 60)).clip(-2, 2))
    x = delta * np.cumsum(rng.normal(0, 0.2, 60))
    for capacity in (None, 16, 64):
        scalar = elfric.TangentialLaw(law, f, capacity=capacity).run(z, x)
        vector = elfric.VectorTangentialLaw(law, f, capacity=capacity).run(z, np.column_stack([x, 0 * x]))
        assert np.array_equal(vector["F"][:, 0], scalar["Fx"]) and not vector["F"][:, 1].any()
        assert np.array_equal(vector["dissipation"], scalar["dissipation"])
    t = np.linspace(0, 6 * np.pi, 200)
    orbit = np.column_stack([0.5 * delta * np.cos(t), 0.5 * delta * np.sin(t)])
    zeta = z0 * (1 + 0.05 * np.sin(3 * t))
    vl = elfric.VectorTangentialLaw(law, f)
    out = vl.run(zeta, orbit)
    assert (np.hypot(out["F"][:, 0], out["F"][:, 1]) <= f * out["Fz"] * (1 + 1e-12)).all()
    assert (np.diff(out["dissipation"]) >= 0).all()
    # the pair spun by 0.7 rad halfway: the rest of the path seen in the turned frame
    a, b = vl.contact(), vl.contact()
    c, s = math.cos(0.7), math.sin(0.7)
    for i in range(200):
        a.step(zeta[i], orbit[i])
        p = orbit[i] if i <= 100 else (c * orbit[i][0] + s * orbit[i][1], -s * orbit[i][0] + c * orbit[i][1])
        b.step(zeta[i], p)
        if i == 100:
            b.twist(-0.7)  # the host's basis turned by +0.7: the memory turns by -0.7 in it
    fa, fb = a.F, b.F
    assert abs(c * fa[0] + s * fa[1] - fb[0]) <= 1e-12 * f * a.Fz
    assert abs(-s * fa[0] + c * fa[1] - fb[1]) <= 1e-12 * f * a.Fz
    assert rel(b.dissipation, a.dissipation) <= 1e-12
    with pytest.raises(ValueError, match="xi"):
        a.step(z0, (math.nan, 0.0))
    assert a.F == fa  # a refused step leaves the state alone
    with pytest.raises(ValueError, match="capacity"):
        elfric.VectorTangentialLaw(law, f, capacity=5)
    with pytest.raises(ValueError, match="axisymmetric"):
        elfric.VectorTangentialLaw(elfric.law("cylinder", R=0.01, pair=STEEL), f, kappa=1.0)
    up = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
    with pytest.raises(ValueError, match="from frame"):
        a.tilt(((1.01, 0, 0), (0, 1, 0), (0, 0, 1)), up)


def law_kappa(law):
    return elfric.TangentialLaw(law, 0.3).kappa


def test_vector_force_control():
    """Two components under force control: along x the scalar step_force's digits; a circular
    force orbit reaches each F to 1e-12 fFz with Coulomb and D >= 0, and the displacement path
    it produces gives the same forces back; refusals raise with the state unchanged."""
    law = elfric.Hertz(R=0.005, pair=STEEL)
    f, z0 = 0.3, 1e-6
    p0 = elfric.TangentialLaw(law, f).contact().step(z0, 0.0).Fz
    fz = p0 * np.array([1, 1, 1, 0.7, 1, 1.2, 1, 0, 1])
    fx = f * fz * np.array([0, 0.5, -0.5, 0.3, 0.5, -0.2, 0.5, 0, 0.4])
    for capacity in (None, 16):
        scalar = elfric.TangentialLaw(law, f, capacity=capacity).run_force(fz, fx)
        vector = elfric.VectorTangentialLaw(law, f, capacity=capacity).run_force(fz, np.column_stack([fx, 0 * fx]))
        assert np.array_equal(vector["F"][:, 0], scalar["Fx"]) and not vector["F"][:, 1].any()
        assert np.array_equal(vector["xi"][:, 0], scalar["xi"])
        assert np.array_equal(vector["dissipation"], scalar["dissipation"])
    t = np.linspace(0, 4 * np.pi, 129)
    forces = 0.6 * f * p0 * np.column_stack([np.cos(t), np.sin(t)])
    vl = elfric.VectorTangentialLaw(law, f)
    out = vl.run_force(np.full(t.size, p0), forces)
    assert (np.hypot(*(out["F"] - forces).T) <= 1e-12 * f * p0).all()
    assert (np.hypot(out["F"][:, 0], out["F"][:, 1]) <= f * out["Fz"] * (1 + 1e-12)).all()
    assert (np.diff(out["dissipation"]) >= 0).all()
    back = vl.run(out["zeta"], out["xi"])
    assert (np.hypot(*(back["F"] - forces).T) <= 1e-10 * f * p0).all()
    c = vl.contact()
    assert c.step_force(p0, 0.2 * f * p0, -0.1 * f * p0) == c.F
    before = (c.F, c.xi, c.zeta, c.dissipation)
    with pytest.raises(elfric.ModelError, match="the contact slides"):
        c.step_force(p0, 0.6 * f * p0, 0.8 * f * p0)
    with pytest.raises(elfric.ModelError, match="the bodies are apart"):
        c.step_force(0.0, 0.0, 1e-9)
    with pytest.raises(ValueError, match="Fy"):
        c.step_force(p0, 0.0, math.nan)
    with pytest.raises(ValueError, match="Fz"):
        c.step_force(-p0, 0.0, 0.0)
    assert (c.F, c.xi, c.zeta, c.dissipation) == before
    with pytest.raises(elfric.ModelError, match="step 1"):
        vl.run_force(np.array([p0, p0]), np.array([[0.0, 0.0], [f * p0, 0.0]]))


def impact_path(n=400, seed=15):
    """An impact-like path: zeta = zeta_p sin(pi t), loaded in many small steps and unloaded to just
    above separation; xi oblique with a reversal and a little noise (as tests/capi/test_capi_merge.cpp)."""
    f, kappa, zeta_p = 0.3, STEEL.kappa, 5e-6
    t = np.arange(1, n) / n
    noise = np.random.default_rng(seed).uniform(-0.02, 0.02, t.size)
    return zeta_p * np.sin(np.pi * t), f * kappa * zeta_p * (0.5 * np.sin(2 * np.pi * t) + 0.4 * t + noise)


def test_merge_rule():
    """merge_rule='force_relative' (docs/history.md, 'merging'): at capacity 4 on an impact path the two
    rules differ, and at the end of unloading force_relative is closer to the exact engine against the
    current f Fz; the rule is kept by pickling; any other name is a ValueError naming it."""
    law, f = elfric.Hertz(R=0.005, pair=STEEL), 0.3
    zeta, xi = impact_path()
    exact = elfric.TangentialLaw(law, f).run(zeta, xi)
    runs = {rule: elfric.TangentialLaw(law, f, capacity=4, merge_rule=rule).run(zeta, xi)
            for rule in ("least_bound", "force_relative")}
    assert runs["least_bound"]["bands"].max() == 4  # the stack was full: the rule was used
    assert np.abs(runs["least_bound"]["Fx"] - runs["force_relative"]["Fx"]).max() > 1e-3 * f * exact["Fz"].max()
    unloading = slice(int(0.9 * zeta.size), None)  # the last tenth: Fz falls to 2 % of its peak
    error = {rule: np.max(np.abs(r["Fx"][unloading] - exact["Fx"][unloading]) / (f * exact["Fz"][unloading]))
             for rule, r in runs.items()}
    assert error["force_relative"] < 0.5 * error["least_bound"], error
    # The default is least_bound; the rule is a property and survives pickling.
    assert np.array_equal(elfric.TangentialLaw(law, f, capacity=4).run(zeta, xi)["Fx"], runs["least_bound"]["Fx"])
    tl = elfric.TangentialLaw(law, f, capacity=4, merge_rule="force_relative")
    assert tl.merge_rule == "force_relative" and pickle.loads(pickle.dumps(tl)).merge_rule == "force_relative"
    c = tl.contact()
    c.run(zeta[:200], xi[:200])
    back = pickle.loads(pickle.dumps(c))
    back.run(zeta[200:], xi[200:])
    assert back.Fx == runs["force_relative"]["Fx"][-1]
    for bad in ("force-relative", "", "LEAST_BOUND"):
        with pytest.raises(ValueError, match=f"merge_rule = '{bad}' must be 'least_bound' or 'force_relative'"):
            elfric.TangentialLaw(law, f, capacity=4, merge_rule=bad)


@pytest.mark.skipif(CLI is None, reason="ELFRIC_CLI not set")
def test_merge_rule_against_the_cli(tmp_path):
    """force_relative from Python equals `elfric history --capacity N --merge-rule force_relative` to the bit."""
    zeta, xi = impact_path()
    path = tmp_path / "impact.csv"
    path.write_text("zeta,xi\n" + "".join(f"{z!r},{x!r}\n" for z, x in zip(zeta, xi)))
    law = elfric.Hertz(R=0.005, pair=STEEL)
    for capacity in (4, 16):
        out = subprocess.run([CLI, "history", "--law", "hertz", "--param", "R=0.005", "--body", "E=2.1e11,nu=0.3",
                              "--friction", "0.3", "--path", str(path), "--capacity", str(capacity),
                              "--merge-rule", "force_relative"], check=True, capture_output=True, text=True).stdout
        rows = out.splitlines()
        column = rows[0].split(",").index("Fx")
        cli_fx = np.array([float(r.split(",")[column]) for r in rows[1:]])
        mine = elfric.TangentialLaw(law, 0.3, capacity=capacity, merge_rule="force_relative").run(zeta, xi)["Fx"]
        assert np.array_equal(cli_fx, mine)
