# SPDX-License-Identifier: LGPL-3.0-or-later
"""pytest suite of eoskit's table tools: read_table() against an independent
parse of the files, inspect_table() against the defects doc/tables.md
records, write_table() -> read_table() bit for bit, written tables loaded
and evaluated by eoskit (as custom, ANEOS and HM80 materials), and every
error."""
import math
import os

import numpy as np
import pytest

import eoskit
from conftest import hm80_ideal_gas_table, need_tables, same_bits

pytestmark = pytest.mark.usefixtures("clean")

SESAME_FILES = ["SESAME_iron_2140.txt", "SESAME_basalt_7530.txt", "SESAME_water_7154.txt",
                "SS08_water.txt", "CMS19_H.txt", "CMS19_He.txt", "CD21_HHe.txt"]
HM80_FILES = ["HM80_HHe.txt", "HM80_ice.txt", "HM80_rock.txt"]


def tokens_after_header(path, header):
    """The file's numbers after its header, parsed by Python (float() is
    correctly rounded, as std::from_chars)."""
    with open(path) as f:
        lines = f.read().split("\n")
    return [float(x) for x in " ".join(lines[header:]).split()]


def ideal_sesame(nr=12, nt=9, g=5. / 3., cv=1e3):
    """A SESAME-style ideal gas: u = cv T, P = (g-1) rho u, c, s."""
    rho = np.geomspace(1e-3, 1e4, nr)
    T = np.geomspace(10., 1e5, nt)
    R, Tg = np.meshgrid(rho, T, indexing="ij")
    u = cv * Tg
    P = (g - 1) * R * u
    c = np.sqrt(g * (g - 1) * u)
    s = cv * np.log(Tg / R ** (g - 1)) + 2e4
    return rho, T, u, P, c, s


@pytest.mark.parametrize("name", SESAME_FILES)
def test_read_sesame_tables_as_the_file_says(name):
    d = need_tables(name)
    path = os.path.join(d, name)
    t = eoskit.read_table(path)
    assert t.format == "SESAME" and t.path == path
    nr, nt = t.rho.size, t.T.size
    v = tokens_after_header(path, 12)
    assert t.version_date == v[0] and (nr, nt) == (v[1], v[2])
    same_bits(t.rho, v[3:3 + nr])
    same_bits(t.T, v[3 + nr:3 + nr + nt])
    rows = np.array(v[3 + nr + nt:]).reshape(nt, nr, 4)  # T outer, rho inner
    for k, name_ in enumerate("uPcs"):
        col = getattr(t, name_)
        assert col.shape == (nr, nt) and col.dtype == np.float64
        same_bits(col, rows[:, :, k].T)
    assert t.shape == (nr, nt)


@pytest.mark.parametrize("name", HM80_FILES)
def test_read_hm80_tables_as_the_file_says(name):
    d = need_tables(name)
    path = os.path.join(d, name)
    t = eoskit.read_table(path)
    assert t.format == "HM80"
    v = tokens_after_header(path, 11)
    assert t.version_date == v[0] == 20230710
    nr, nu = int(v[3]), int(v[6])
    assert (t.log_rho_min, t.log_rho_max, t.log_u_min, t.log_u_max) == (v[1], v[2], v[4], v[5])
    assert t.P.shape == t.T.shape == (nr, nu)
    same_bits(t.P.ravel(), v[7:7 + nr * nu])
    same_bits(t.T.ravel(), v[7 + nr * nu:])
    # The grid as SWIFT computes it: log_min + i * (log_max - log_min) / (n - 1).
    step = (v[2] - v[1]) / (nr - 1)
    assert t.log_rho_step == step and t.log_rho[-1] == v[1] + (nr - 1) * step
    same_bits(t.rho, np.exp(t.log_rho))
    assert t.u.size == nu


def test_format_is_told_from_the_header_or_given(tmp_path):
    p = tmp_path / "h.txt"
    p.write_text(hm80_ideal_gas_table())
    assert eoskit.read_table(p).format == "HM80"  # a pathlib.Path
    assert eoskit.read_table(str(p), format="hm80").format == "HM80"
    # The SESAME reader on an HM80 file: its own message, with file and line.
    with pytest.raises(eoskit.Error) as e:
        eoskit.read_table(p, format="SESAME")
    assert str(p) in str(e.value) and "line" in str(e.value)
    assert e.value.status == eoskit.EOS_EPARSE
    with pytest.raises(ValueError, match="format 'ANEOS2'"):
        eoskit.read_table(p, format="ANEOS2")


def test_read_errors_carry_eoskits_message(tmp_path):
    missing = tmp_path / "missing.txt"
    with pytest.raises(eoskit.Error) as e:
        eoskit.read_table(missing)
    assert e.value.status == eoskit.EOS_EFILE and str(missing) in str(e.value)
    with pytest.raises(eoskit.Error) as e:
        eoskit.read_table(tmp_path)  # a folder
    assert e.value.status == eoskit.EOS_EFILE and str(tmp_path) in str(e.value)
    if os.path.exists("/dev/zero"):  # no line ends: refused from its first bytes
        with pytest.raises(eoskit.Error, match="0 '#' header lines"):
            eoskit.read_table("/dev/zero")
    p = tmp_path / "ten.txt"
    p.write_text("# one\n" * 10 + "20230710\n")
    with pytest.raises(eoskit.Error, match="10 '#' header lines") as e:
        eoskit.read_table(p)
    assert e.value.status == eoskit.EOS_EPARSE
    # Truncated: the reader says how far it got, and where.
    rho, T, u, P, c, s = ideal_sesame()
    good = tmp_path / "good.txt"
    eoskit.write_table(good, eoskit.sesame_table(rho, T, u, P, c, s, version_date=20240101))
    text = good.read_text()
    cut = tmp_path / "cut.txt"
    cut.write_text(text[:len(text) // 2])
    with pytest.raises(eoskit.Error, match="file ends after") as e:
        eoskit.read_table(cut)
    assert str(cut) in str(e.value) and e.value.status == eoskit.EOS_EPARSE
    with pytest.raises(eoskit.Error) as e:
        eoskit.read_table(good, version_date=20230710)
    assert e.value.status == eoskit.EOS_EVERSION and "20240101" in str(e.value)


def defects(t):
    return {d.kind: d for d in eoskit.inspect_table(t)}


def test_inspect_finds_the_documented_defects():
    """The counts doc/tables.md records for the mirror."""
    d = need_tables("SESAME_iron_2140.txt", "HM80_ice.txt", "CMS19_H.txt", "HM80_HHe.txt")
    iron = defects(os.path.join(d, "SESAME_iron_2140.txt"))
    assert iron["P_non_positive"].count == 84
    assert iron["c_independent_of_T"].count == 100 and iron["c_independent_of_T"].unit == "rho rows"
    assert iron["c_independent_of_T"].i_T is None
    assert iron["s_non_positive"].count == 2323 == iron["s_non_positive"].of
    assert iron["u_flat"].count == 72
    ice = defects(eoskit.read_table(os.path.join(d, "HM80_ice.txt")))
    assert set(ice) == {"T_non_positive"}
    assert ice["T_non_positive"].count == 1258 and ice["T_non_positive"].i_rho == 79
    h = defects(os.path.join(d, "CMS19_H.txt"))
    assert h["non_finite"].count == 2
    assert (h["non_finite"].i_rho, h["non_finite"].i_T) == (237, 16)
    assert h["P_too_large"].count == 44
    hhe = defects(os.path.join(d, "HM80_HHe.txt"))
    assert set(hhe) == {"P_decreasing"} and hhe["P_decreasing"].count == 1032
    assert hhe["P_decreasing"].of == 9900 and hhe["P_decreasing"].unit == "u-steps"
    s = eoskit.table_summary(os.path.join(d, "HM80_HHe.txt"))
    assert s.startswith(os.path.join(d, "HM80_HHe.txt") + " (HM80, 100 x 100): defects found")
    assert "P falling with u: 1032 of 9900 u-steps (10.4%)" in s


def test_inspect_arrays_changed_in_python():
    rho, T, u, P, c, s = ideal_sesame()
    t = eoskit.sesame_table(rho, T, u, P, c, s, version_date=20240101)
    assert eoskit.inspect_table(t) == []
    assert "no defects found" in t.summary()
    t.P = t.P.copy()
    t.P[3, 4] = -1.
    t.P[5, 2] = np.inf
    t.u = t.u.copy()
    t.u[7, 6] = t.u[7, 5]
    found = defects(t)
    assert found["P_non_positive"] == eoskit.TableDefect(
        "P_non_positive", "P <= 0", 1, 12 * 9, "entries", 3, 4)
    assert (found["non_finite"].count, found["non_finite"].i_rho, found["non_finite"].i_T) \
        == (1, 5, 2)
    assert found["u_flat"].count == 1 and (found["u_flat"].i_rho, found["u_flat"].i_T) == (7, 6)
    h = eoskit.hm80_table(0., 5., 1., 9., np.ones((4, 6)), np.ones((4, 6)), 20230710)
    h.T[2, 3] = 0.
    assert [(d.kind, d.count, d.i_rho, d.i_T) for d in h.inspect()] == [
        ("T_non_positive", 1, 2, 3), ("T_decreasing", 1, 2, 3)]


def test_write_read_round_trip_is_bit_identical(tmp_path):
    rho, T, u, P, c, s = ideal_sesame()
    # Values a writer gets wrong most easily.
    u[0, :7] = [0.1, 1 / 3, -0.0, 5e-324, np.inf, -np.inf, np.nan]
    P[1, :3] = [1.7976931348623157e308, 2.2250738585072014e-308, 123456789012345678.]
    t = eoskit.sesame_table(rho, T, u, P, c, s, version_date=20240101)
    p = tmp_path / "t.txt"
    eoskit.write_table(p, t, material="round trip")
    with open(p) as f:
        assert f.readline() == "# Material round trip\n"
    back = eoskit.read_table(p)
    assert back.format == "SESAME" and back.version_date == 20240101
    for k in ("rho", "T", "u", "P", "c", "s"):
        same_bits(getattr(back, k), getattr(t, k))
    assert math.copysign(1., back.u[0, 2]) == -1.  # -0.0 kept
    h = eoskit.hm80_table(-6.9, 9.2, 1. / 3., 20.7, P[:, :5] + 1., T[None, :5] * rho[:, None],
                          version_date=20230710)
    eoskit.write_table(tmp_path / "h.txt", h)
    hb = eoskit.read_table(tmp_path / "h.txt")
    assert hb.format == "HM80"
    for k in ("log_rho_min", "log_rho_max", "log_u_min", "log_u_max", "log_rho_step",
              "log_u_step"):
        assert getattr(hb, k) == getattr(h, k), k
    for k in ("P", "T", "log_rho", "log_u", "rho", "u"):
        same_bits(getattr(hb, k), getattr(h, k))


@pytest.mark.parametrize("name", SESAME_FILES[:1] + SESAME_FILES[3:5] + HM80_FILES[:1])
def test_real_tables_round_trip(tmp_path, name):
    d = need_tables(name)
    t = eoskit.read_table(os.path.join(d, name))
    t.write(tmp_path / name)
    b = eoskit.read_table(tmp_path / name, version_date=t.version_date)
    names = ("rho", "T", "u", "P", "c", "s") if t.format == "SESAME" else ("P", "T", "rho", "u")
    for k in names:
        same_bits(getattr(b, k), getattr(t, k))
    assert eoskit.inspect_table(b) == eoskit.inspect_table(t)


STATES = dict(n=2000, seed=5)


def random_states(rho_range, u_range, n, seed):
    g = np.random.default_rng(seed)
    rho = np.exp(g.uniform(*np.log(rho_range), n)).astype(np.float32)
    u = np.exp(g.uniform(*np.log(u_range), n)).astype(np.float32)
    return rho, u


@pytest.mark.skipif(not eoskit.PLANETARY, reason="tables load as materials in the planetary build")
def test_written_copy_of_a_real_table_loads_as_custom_material(tmp_path):
    """SESAME iron 2140, read and written by Python, loaded as custom table 0
    (MaterialID 900): the same bits as the original loaded as material 300."""
    d = need_tables("SESAME_iron_2140.txt")
    t = eoskit.read_table(os.path.join(d, "SESAME_iron_2140.txt"))
    copy = tmp_path / "iron_copy.txt"
    t.write(copy, material="SESAME iron copy")
    params = tmp_path / "p.yml"
    params.write_text("EoS:\n  planetary_custom_0_table_file: %s\n"
                      "  planetary_SESAME_iron_table_file: %s\n"
                      % (copy, os.path.join(d, "SESAME_iron_2140.txt")))
    eoskit.init(params=str(params), materials=[300, 900])
    rho, u = random_states((1e3, 3e4), (1e4, 1e8), **STATES)
    for f in (eoskit.pressure, eoskit.soundspeed, eoskit.temperature, eoskit.entropy):
        a, b = f(rho, u, 300), f(rho, u, 900)
        assert np.isfinite(a).mean() > 0.9
        np.testing.assert_array_equal(a.view(np.uint32), b.view(np.uint32), err_msg=f.__name__)


@pytest.mark.skipif(not eoskit.PLANETARY, reason="tables load as materials in the planetary build")
def test_table_made_from_arrays_is_evaluated_by_eoskit(tmp_path):
    """An ideal gas written as a SESAME-style table: loaded as custom table 1
    and as ANEOS forsterite (400, its key), and as HM80 rock (202), eoskit's
    P at the grid nodes is the table's."""
    rho, T, u, P, c, s = ideal_sesame(nr=40, nt=30)
    sesame = eoskit.sesame_table(rho, T, u, P, c, s, version_date=20220714)
    sesame.write(tmp_path / "gas.txt")
    log_rho, log_u = (math.log(1e-3), math.log(1e4)), (math.log(1e4), math.log(1e8))
    nr, nu = 50, 60
    R = np.exp(np.linspace(*log_rho, nr))[:, None]
    U = np.exp(np.linspace(*log_u, nu))[None, :]
    hm80 = eoskit.hm80_table(*log_rho, *log_u, (2. / 3.) * R * U, U / 1e3 + 0 * R,
                             version_date=20230710)
    hm80.write(tmp_path / "gas_hm80.txt")
    params = tmp_path / "p.yml"
    params.write_text("EoS:\n  planetary_custom_1_table_file: %s\n"
                      "  planetary_ANEOS_forsterite_table_file: %s\n"
                      "  planetary_HM80_rock_table_file: %s\n"
                      % (tmp_path / "gas.txt", tmp_path / "gas.txt", tmp_path / "gas_hm80.txt"))
    eoskit.init(params=str(params), materials=[901, 400, 202])
    i, j = np.meshgrid(np.arange(2, 38), np.arange(2, 28), indexing="ij")
    for m in (901, 400):
        got = eoskit.pressure(rho[i], u[i, j], m)
        np.testing.assert_allclose(got, P[i, j], rtol=1e-4, err_msg=str(m))
        np.testing.assert_allclose(eoskit.temperature(rho[i], u[i, j], m), T[j], rtol=1e-4)
    r_in, u_in = random_states((1e-2, 1e3), (1e5, 1e7), **STATES)
    np.testing.assert_allclose(eoskit.pressure(r_in, u_in, 202),
                               (2. / 3.) * r_in.astype(float) * u_in, rtol=1e-3)
    np.testing.assert_allclose(eoskit.temperature(r_in, u_in, 202), u_in / 1e3, rtol=1e-3)


def test_write_refuses_what_eoskit_could_not_read(tmp_path):
    rho, T, u, P, c, s = ideal_sesame()
    p = tmp_path / "bad.txt"

    def refused(table, part, status=eoskit.EOS_EINVAL, path=p):
        with pytest.raises(eoskit.Error) as e:
            eoskit.write_table(path, table)
        assert e.value.status == status, str(e.value)
        assert part in str(e.value), str(e.value)
        assert not os.path.exists(path)
        return e.value

    t = eoskit.sesame_table(rho, T, u, P, c, s, version_date=20240101)
    t.rho = rho.copy()
    t.rho[4] = t.rho[3]
    e = refused(t, "rho[4]")
    assert "strictly increasing" in str(e) and str(p) in str(e)
    t.rho = rho.copy()
    t.rho[0] = np.nan
    refused(t, "rho[0] = nan")
    t.rho = rho
    t.version_date = 2024
    refused(t, "version_date 2024")
    t.version_date = 20240101
    t.c = c[:, :-1]
    refused(t, "c has shape (12, 8) (expected (num_rho, num_T) = (12, 9))")
    t.c = c
    refused(t, "cannot create", eoskit.EOS_EFILE, tmp_path / "no" / "dir" / "t.txt")
    with pytest.raises(eoskit.Error, match="u has 1 dimensions"):
        eoskit.sesame_table(rho, T, u.ravel(), P, c, s)
    with pytest.raises(eoskit.Error, match="P has shape"):
        eoskit.hm80_table(0., 1., 0., 1., np.ones((3, 4)), np.ones((4, 3)))
    h = eoskit.hm80_table(0., 1., 0., 1., np.ones((3, 4)), np.ones((3, 4)), 20230710)
    h.log_u_max = -1.
    refused(h, "log_u_max is not above log_u_min")
    with pytest.raises(TypeError, match="eoskit.Table"):
        eoskit.write_table(p, {"rho": rho})
    with pytest.raises(TypeError, match="real numbers"):
        eoskit.sesame_table(["a"] * 12, T, u, P, c, s)
