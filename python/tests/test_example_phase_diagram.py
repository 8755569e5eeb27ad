# SPDX-License-Identifier: LGPL-3.0-or-later
"""examples/python/phase_diagram.py on a small snapshot made here: a
3000-particle Earth-like planet (eoskit planet), one step of eoskit sph
(a SWIFT snapshot: Densities, InternalEnergies), then the script: its PNG
exists, every T and s is finite and is eoskit's value."""
import os
import subprocess
import sys

import numpy as np
import pytest

import eoskit
from conftest import program

pytestmark = pytest.mark.skipif(not eoskit.PLANETARY, reason="planets need MaterialIDs")

PLANET = """Planet:
  name:                small_earth
  layer_1_material:    Til_iron
  layer_1_T_rho:       power=2
  layer_2_material:    Til_granite
  layer_2_T_rho:       power=2
  surface_pressure:    1e5
  surface_temperature: 500
  mass:                1 M_earth
  radius:              1 R_earth
  plot:                none
Particles:
  number:              3000
  file:                small_earth.hdf5
"""

ONE_STEP = """TimeIntegration:
  time_end: 1
  dt_max: 1
Snapshots:
  basename: snap
  delta_time: 1
InitialConditions:
  file_name: small_earth.hdf5
"""


def run(cmd, cwd):
    res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    assert res.returncode == 0, "%s\n%s%s" % (cmd, res.stdout, res.stderr)
    return res.stdout


def test_phase_diagram_example(tmp_path):
    pytest.importorskip("h5py")
    pytest.importorskip("matplotlib")
    exe = program()
    if exe is None:
        pytest.skip("no eoskit program in this build (configure --disable-program)")
    (tmp_path / "planet.yml").write_text(PLANET)
    run([exe, "planet", "planet.yml"], tmp_path)
    (tmp_path / "one_step.yml").write_text(ONE_STEP)
    run([exe, "sph", "one_step.yml", "--quiet"], tmp_path)
    snap = tmp_path / "snap_0000.hdf5"
    assert snap.is_file()
    script = os.path.join(os.environ["EOSKIT_SOURCE_DIR"], "examples", "python",
                          "phase_diagram.py")
    out = run([sys.executable, script, str(snap), "-o", "pd.png", "--values", "v.npz"],
              tmp_path)
    png = tmp_path / "pd.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 10000
    assert "MaterialID 100 (" in out and "MaterialID 101 (" in out
    v = np.load(tmp_path / "v.npz")
    assert v["T"].size == 3000 and set(v["mat_id"].tolist()) == {100, 101}
    assert np.isfinite(v["T"]).all() and np.isfinite(v["s"]).all()
    # T = 0 only where SPH mixes iron's density into granite at the boundary.
    assert (v["T"] >= 0).all() and (v["T"] > 0).mean() > 0.8
    # The script's T and s are eoskit's (SI build: no unit conversion).
    eoskit.init(materials=[100, 101])
    np.testing.assert_array_equal(v["T"], eoskit.temperature(v["rho"], v["u"], v["mat_id"]))
    np.testing.assert_array_equal(v["s"], eoskit.entropy(v["rho"], v["u"], v["mat_id"]))
    # The core's particles near the profile's core temperatures (the SPH
    # densities, not the profile's, set T: T(rho, u) is steep in rho).
    p = eoskit.planet(tmp_path / "planet.yml", particles=0)
    core = np.median(v["T"][v["mat_id"] == 100])
    assert p.T[p.mat_id == 100].min() * 0.8 < core < p.T_c * 1.2


def test_phase_diagram_names_a_bad_file(tmp_path):
    h5py = pytest.importorskip("h5py")
    pytest.importorskip("matplotlib")
    script = os.path.join(os.environ["EOSKIT_SOURCE_DIR"], "examples", "python",
                          "phase_diagram.py")
    bad = tmp_path / "bad.hdf5"
    with h5py.File(bad, "w") as f:
        f.create_group("PartType0").create_dataset("Densities", data=np.ones(3))
    res = subprocess.run([sys.executable, script, str(bad)], cwd=tmp_path,
                         capture_output=True, text=True)
    assert res.returncode != 0
    assert str(bad) in res.stderr and "InternalEnergies" in res.stderr


def test_phase_diagram_with_a_sesame_table_outline(tmp_path):
    """A SESAME iron snapshot (written here) with the table file's own grid
    as the outline (--table 300=FILE)."""
    h5py = pytest.importorskip("h5py")
    pytest.importorskip("matplotlib")
    from conftest import need_tables
    d = need_tables("SESAME_iron_2140.txt")
    g = np.random.default_rng(2)
    snap = tmp_path / "iron.hdf5"
    with h5py.File(snap, "w") as f:
        p = f.create_group("PartType0")
        p["Densities"] = g.uniform(7000., 12000., 400)
        p["InternalEnergies"] = g.uniform(1e5, 1e7, 400)
        p["MaterialIDs"] = np.full(400, 300, np.int32)
    script = os.path.join(os.environ["EOSKIT_SOURCE_DIR"], "examples", "python",
                          "phase_diagram.py")
    table = os.path.join(d, "SESAME_iron_2140.txt")
    out = run([sys.executable, script, str(snap), "-o", "iron.png", "--tables", d,
               "--table", "300=" + table, "--values", "v.npz"], tmp_path)
    assert (tmp_path / "iron.png").stat().st_size > 10000
    assert "MaterialID 300 (SESAME iron 2140): 400 particles" in out
    v = np.load(tmp_path / "v.npz")
    assert np.isfinite(v["T"]).all() and np.isfinite(v["s"]).all()
    res = subprocess.run([sys.executable, script, str(snap), "--tables", d, "--table", "300"],
                         cwd=tmp_path, capture_output=True, text=True)
    assert res.returncode != 0 and "expected ID=FILE" in res.stderr
