# SPDX-License-Identifier: LGPL-3.0-or-later
"""Shared set-up of the eoskit Python tests (run by python/test_python.sh)."""
import atexit
import math
import os
import tempfile

import numpy as np
import pytest

import eoskit


def hm80_ideal_gas_table(lr0=-6.9, lr1=9.2, lu0=9.2, lu1=20.7, n=40, g=5. / 3., cv=1e4):
    """A small HM80-format table of an ideal gas (P = (g-1) rho u, T = u / cv)."""
    lines = ["# synthetic ideal-gas HM80 table"] * 11
    lines.append("20230710")
    lines.append("%.10e %.10e %d %.10e %.10e %d" % (lr0, lr1, n, lu0, lu1, n))
    rho = [math.exp(lr0 + (lr1 - lr0) * i / (n - 1)) for i in range(n)]
    u = [math.exp(lu0 + (lu1 - lu0) * j / (n - 1)) for j in range(n)]
    for block in (lambda r, e: (g - 1) * r * e, lambda r, e: e / cv):
        for r in rho:
            lines.append(" ".join("%.10e" % block(r, e) for e in u))
    return "\n".join(lines) + "\n"


@pytest.fixture
def clean():
    """No state before and after the test."""
    eoskit.clean()
    yield
    eoskit.clean()


@pytest.fixture
def planetary_params(tmp_path):
    """A parameter file with a synthetic HM80 rock table (material 202)."""
    table = tmp_path / "hm80_rock.txt"
    table.write_text(hm80_ideal_gas_table())
    params = tmp_path / "params.yml"
    params.write_text("EoS:\n  planetary_HM80_rock_table_file: %s\n" % table)
    return str(params)


# The materials of the tests: those without a table of their own, and the
# synthetic HM80 rock table; (rho, u) ranges around their reference states.
PLANETARY_IDS = [0, 100, 101, 102, 103, 104, 202]
IDS = PLANETARY_IDS if eoskit.PLANETARY else [0]


# The isothermal-gas build needs EoS:isothermal_internal_energy (there is no
# default for it): a parameter file with it, made once per session.
ISOTHERMAL = eoskit.info()["equation_of_state"] == "isothermal-gas"
_gas_params = []


def gas_params():
    """The parameter file a gas build's init needs (the isothermal gas's
    u_iso = 1e5 J/kg), or None (the ideal gas needs none)."""
    if ISOTHERMAL and not _gas_params:
        fd, path = tempfile.mkstemp(prefix="eoskit_isothermal_", suffix=".yml")
        with os.fdopen(fd, "w") as f:
            f.write("EoS:\n  isothermal_internal_energy: 1.0e5\n")
        atexit.register(os.remove, path)
        _gas_params.append(path)
    return _gas_params[0] if _gas_params else None


def init_all(params):
    eoskit.init(params=params if eoskit.PLANETARY else gas_params(),
                materials=IDS if eoskit.PLANETARY else None)


def states(n, seed=1):
    """n states per material: (mat_id, rho, u) float32, log-uniform within
    two decades of each material's reference state."""
    g = np.random.default_rng(seed)
    mats, rho, u = [], [], []
    for m in eoskit.materials():
        if not m.loaded:
            continue
        mats.append(np.full(n, m.id, np.int32))
        rho.append((m.rho_ref * 10 ** g.uniform(-1, 1, n)).astype(np.float32))
        u.append((m.u_ref * 10 ** g.uniform(-2, 2, n)).astype(np.float32))
    return np.concatenate(mats), np.concatenate(rho), np.concatenate(u)


def program():
    """The eoskit program of this build, or None."""
    p = os.environ.get("EOSKIT_PROGRAM")
    return p if p and os.access(p, os.X_OK) else None


def need_tables(*files):
    """The folder of the real tables (tests/tables.sh's rule, found by
    test_python.sh), skipping the test when one of `files` is not there
    (failing instead with EOSKIT_REQUIRE_TABLES=1)."""
    d = os.environ.get("EOSKIT_TEST_TABLES", "")
    missing = [f for f in files if not (d and os.path.isfile(os.path.join(d, f)))]
    if missing:
        why = ("tables not found: %s (EOSKIT_TABLE_MIRROR, or examples/EoSTables/"
               "get_eos_tables.sh)" % ", ".join(missing))
        if os.environ.get("EOSKIT_REQUIRE_TABLES") == "1":
            pytest.fail(why + " (EOSKIT_REQUIRE_TABLES=1)")
        pytest.skip(why)
    return d


def same_bits(a, b):
    """float64 arrays equal bit for bit (NaN: any NaN)."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    assert a.shape == b.shape
    nan = np.isnan(a)
    np.testing.assert_array_equal(nan, np.isnan(b))
    np.testing.assert_array_equal(a[~nan].view(np.uint64), b[~nan].view(np.uint64))
