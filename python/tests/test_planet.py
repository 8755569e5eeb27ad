# SPDX-License-Identifier: LGPL-3.0-or-later
"""pytest suite of eoskit.planet(): the profile, the particles and the
density check of `eoskit planet FILE --check` (its TSV at the TSV's 12
digits, its IC file's fields bit for bit, its printed check at its 6
digits), keys given from Python, and the errors."""
import os
import re
import subprocess

import numpy as np
import pytest

import eoskit
from conftest import program, same_bits

pytestmark = [pytest.mark.usefixtures("clean"),
              pytest.mark.skipif(not eoskit.PLANETARY, reason="planets need MaterialIDs")]

KEYS = dict(layer_1_material="Til_iron", layer_1_T_rho="power=2",
            layer_2_material="Til_granite", layer_2_T_rho="power=2",
            surface_pressure=1e5, surface_temperature=500, mass="1 M_earth",
            radius="1 R_earth", profile_points=400)
PARTICLES = 3000


def planet_file(tmp_path, name="small_earth", **extra):
    keys = dict(KEYS, name=name, **extra)
    text = "Planet:\n" + "".join("  %s: %s\n" % kv for kv in keys.items())
    text += "Particles:\n  number: %d\n  seed: 3\n" % PARTICLES
    p = tmp_path / (name + ".yml")
    p.write_text(text)
    return p


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """eoskit planet FILE --check: its stdout, TSV and IC file."""
    exe = program()
    if exe is None:
        pytest.skip("no eoskit program in this build (configure --disable-program)")
    d = tmp_path_factory.mktemp("cli")
    f = planet_file(d)
    res = subprocess.run([exe, "planet", str(f), "--check", "--no-plot", "-o", str(d / "out")],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return f, res.stdout, d / "out" / "small_earth_profile.tsv", d / "out" / "small_earth.hdf5"


def g12(x):
    return "%.12g" % x


def test_profile_equals_eoskit_planet_tsv(cli_run):
    f, stdout, tsv, _ = cli_run
    p = eoskit.planet(f, check=True)
    rows = [line.split("\t") for line in tsv.read_text().splitlines()
            if line and not line.startswith("#")]
    assert rows[0] == ["r", "m", "rho", "P", "T", "u", "s", "mat_id"]
    rows = rows[1:]
    assert len(rows) == p.r.size
    for k, col in enumerate(("r", "m", "rho", "P", "T", "u", "s")):
        assert [r[k] for r in rows] == [g12(x) for x in getattr(p, col)], col
    assert [int(r[7]) for r in rows] == list(p.mat_id)
    header = tsv.read_text()
    assert "# M = %s kg, R = %s m, I/(M R^2) = %s" % (
        g12(p.mass), g12(p.radius), g12(p.moment_of_inertia_factor)) in header
    for k in range(2):
        assert "# layer %d: outer radius %s m, mass %s kg, %s" % (
            k + 1, g12(p.layer_radius[k]), g12(p.layer_mass[k]), p.layers[k]) in header
    assert "# solved for %s: tolerance %s, %d integrations, %d steps" % (
        p.solved_for, "%g" % p.tolerance, p.integrations, p.steps) in header
    # The summary line (7 digits).
    assert ("small_earth: M = %.7g kg, R = %.7g m, R_1 = %.7g m, P_c = %.7g Pa, T_c = %.7g K, "
            "rho_c = %.7g kg/m^3" % (p.mass, p.radius, p.layer_radius[0], p.P_c, p.T_c,
                                     p.rho_c)) in stdout
    assert p.name == "small_earth" and p.solved_for == "R_1 given the rest"
    assert p.layer.tolist() == sorted(p.layer.tolist()) and set(p.mat_id) == {100, 101}
    assert p.mass == 5.9724e24 and p.radius == 6.371e6


def test_particles_equal_eoskit_planets_ic_file(cli_run):
    h5py = pytest.importorskip("h5py")
    f, stdout, _, ic = cli_run
    p = eoskit.planet(f, check=True)
    q = p.particles
    assert q["m"].size == PARTICLES and q["x"].shape == (PARTICLES, 3)
    with h5py.File(ic, "r") as h:
        g = h["PartType0"]
        box = h["Header"].attrs["BoxSize"]
        same_bits(g["Masses"][:], q["m"])
        # SWIFT's IC names.
        same_bits(g["SmoothingLength"][:], q["h"])
        same_bits(g["Density"][:], q["rho"])
        same_bits(g["InternalEnergy"][:], q["u"])
        same_bits(g["Pressures"][:], q["P"])
        same_bits(g["Temperatures"][:], q["T"])
        same_bits(g["Entropies"][:], q["s"])
        np.testing.assert_array_equal(g["MaterialIDs"][:], q["mat_id"])
        # The IC file shifts the planet to the box centre.
        same_bits(g["Coordinates"][:], q["x"] + 0.5 * np.asarray(box)[None, :])
    assert "%d particles of %.6g kg in %d shells" % (PARTICLES, q["m"][0],
                                                      q["num_shells"]) in stdout
    # The density check as eoskit planet --check prints it (6 digits).
    assert len(p.density_check) == 2
    for c in p.density_check:
        line = ("  layer %d (MaterialID %d): all %d: median %.6g, p95 %.6g; interior %d: "
                "median %.6g, p95 %.6g, bias %.6g" % (
                    c.layer + 1, c.mat_id, c.count, c.median, c.p95, c.interior_count,
                    c.interior_median, c.interior_p95, c.interior_bias))
        assert line in stdout, line
        assert c.median < 0.05


def test_keys_from_python_equal_the_file(tmp_path):
    f = planet_file(tmp_path, name="k")
    a = eoskit.planet(f, particles=0)
    assert a.particles is None
    b = eoskit.planet(name="k", **KEYS)
    for col in ("r", "m", "rho", "P", "T", "u", "s"):
        same_bits(getattr(a, col), getattr(b, col))
    assert a.layer_radius == b.layer_radius
    # A key given from Python replaces the file's.
    hot = planet_file(tmp_path, name="hot", surface_temperature=1500)
    c = eoskit.planet(hot, particles=0)
    d = eoskit.planet(f, surface_temperature=1500.0, name="hot", particles=0)
    same_bits(c.T, d.T)
    assert d.T[-1] == 1500.
    # The EoS stays initialised with the planet's materials.
    T = eoskit.temperature(d.rho, d.u, d.mat_id)
    np.testing.assert_allclose(T, d.T, rtol=2e-3)
    # Particles from Python: number, seed, eta.
    e = eoskit.planet(name="k", particles=500, seed=3, resolution_eta=1.5, **KEYS)
    g = eoskit.planet(name="k", particles=500, seed=4, **KEYS)
    assert e.particles["m"].size == g.particles["m"].size == 500
    assert not np.array_equal(e.particles["x"], g.particles["x"])
    np.testing.assert_allclose(e.particles["h"], 1.5 * (e.particles["m"] /
                                                        e.particles["rho"]) ** (1. / 3.))


def test_init_false_uses_the_eos_as_initialised(tmp_path):
    eoskit.init(materials=[100, 101])
    a = eoskit.planet(init=False, **KEYS)
    eoskit.init(materials=[101])
    with pytest.raises(eoskit.Error, match="layer 1: material 100 .* is not loaded") as e:
        eoskit.planet(init=False, **KEYS)
    assert e.value.status == eoskit.EOS_EMATERIAL
    b = eoskit.planet(**KEYS)
    same_bits(a.rho, b.rho)


def test_errors_name_the_key_and_the_layer(tmp_path):
    with pytest.raises(eoskit.Error, match="surface_pressure") as e:
        eoskit.planet(**{k: v for k, v in KEYS.items() if k != "surface_pressure"})
    assert "eoskit.planet()" in str(e.value) and e.value.status == eoskit.EOS_EINVAL
    with pytest.raises(eoskit.Error, match="Planet:colour.*unknown key"):
        eoskit.planet(colour="blue", **KEYS)
    with pytest.raises(eoskit.Error, match="Til_granit"):
        eoskit.planet(**dict(KEYS, layer_2_material="Til_granit"))
    with pytest.raises(eoskit.Error, match="mass"):
        eoskit.planet(**dict(KEYS, mass="1 M_jupiter"))
    f = planet_file(tmp_path, name="e")
    with pytest.raises(eoskit.Error) as e:
        eoskit.planet(f, layer_1_material="SESAME_iron", tables=str(tmp_path))
    assert str(f) in str(e.value) and "layer 1" in str(e.value)
    body = "".join("  %s: %s\n" % kv for kv in KEYS.items())
    impact = tmp_path / "impact.yml"
    impact.write_text("Target:\n" + body + "Impactor:\n" + body.replace("1 M_earth", "0.1 M_earth")
                      + "Impact:\n  number: 10\n  impact_angle: 45\n  speed_at_contact: 1 v_esc\n"
                      "  separation: 3 R_contact\n")
    with pytest.raises(eoskit.Error, match="an impact file .* makes one planet") as e:
        eoskit.planet(impact)
    assert str(impact) in str(e.value)
    missing = tmp_path / "missing.yml"
    with pytest.raises(eoskit.Error) as e:
        eoskit.planet(missing)
    assert str(missing) in str(e.value) and e.value.status == eoskit.EOS_EFILE
    with pytest.raises(eoskit.Error, match="check=True"):
        eoskit.planet(check=True, **KEYS)
    with pytest.raises(ValueError, match="particles"):
        eoskit.planet(particles=-5, **KEYS)
    with pytest.raises(TypeError, match="planet file, or the Planet: keys"):
        eoskit.planet()
    with pytest.raises(TypeError, match="mass"):
        eoskit.planet(**dict(KEYS, mass=[1.0]))
    assert re.match(r"eoskit\.Planet\('planet'", repr(eoskit.planet(**KEYS)))
    assert not os.path.exists("planet_profile.tsv")  # planet() writes no file
