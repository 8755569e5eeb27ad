# SPDX-License-Identifier: LGPL-3.0-or-later
"""pytest suite of the Python module eoskit: values bit for bit those of the
C API (the scalar C functions, and eoskit eval), broadcasting, dtypes, every
error path, threads."""
import subprocess
import threading
import time

import numpy as np
import pytest

import eoskit
from conftest import IDS, gas_params, init_all, program, states

pytestmark = pytest.mark.usefixtures("clean")

FUNCTIONS = [f for f in eoskit._FUNCTIONS]
NAMES = [swift[len("gas_"):] for swift, _, _ in FUNCTIONS]


def bits(x):
    return np.asarray(x, np.float32).view(np.uint32)


def second_argument(inputs, rho, u, mat):
    """Consistent second arguments for each kind of input (from the forward
    functions at (rho, u)), and the first one (rho, or P for rho(P, .))."""
    P = eoskit.pressure(rho, u, mat)
    T = eoskit.temperature(rho, u, mat)
    s = eoskit.entropy(rho, u, mat)
    return {"rho_u": (rho, u), "rho_entropy": (rho, s), "rho_P": (rho, P),
            "rho_T": (rho, T), "P_T": (P, T), "P_u": (P, u)}[inputs]


def test_info_and_materials(planetary_params):
    i = eoskit.info()
    assert i["initialised"] is False
    assert i["equation_of_state"] in ("ideal-gas", "isothermal-gas", "planetary")
    assert set(i) >= {"version", "adiabatic_index", "hydro_dimension", "units", "text"}
    reg = eoskit.materials()
    assert all(isinstance(m, eoskit.Material) for m in reg)
    # The gas builds' one material is built in (loaded before init).
    assert not any(m.loaded for m in reg) if eoskit.PLANETARY else all(m.loaded for m in reg)
    init_all(planetary_params)
    loaded = {m.id for m in eoskit.materials() if m.loaded}
    assert loaded == set(IDS)
    i = eoskit.info()
    assert i["initialised"] is True and i["text"]
    assert i["units"]["UnitLength_in_cgs"] == 100.0
    assert eoskit.internal_to_si("density") == 1.0


@pytest.mark.skipif(not eoskit.PLANETARY, reason="the planetary build's MaterialIDs")
def test_issue_example():
    eoskit.init(materials=[101])
    P = eoskit.pressure([2700.], [1e6], 101)
    assert isinstance(P, np.ndarray) and P.shape == (1,) and P.dtype == np.float64
    assert P[0] > 0


@pytest.mark.parametrize("index", range(len(FUNCTIONS)), ids=NAMES)
def test_every_function_batch_equals_scalar_c(planetary_params, index):
    """Every function over a sample of every material: the vectorised path
    (the planetary batch API on several threads) gives the bits of the
    scalar C function, state by state, for one ID and for mixed IDs."""
    init_all(planetary_params)
    mat, rho, u = states(300)
    swift, _, inputs = FUNCTIONS[index]
    a, b = second_argument(inputs, rho, u, mat)
    f = getattr(eoskit, swift[len("gas_"):])
    got = f(a.astype(np.float32), b.astype(np.float32), mat)
    scalar = eoskit._evaluate(index, swift, a.astype(np.float32), b.astype(np.float32), mat,
                              batch=False)
    assert got.dtype == np.float32
    np.testing.assert_array_equal(bits(got), bits(scalar))
    for m in IDS:
        sel = mat == m
        one = f(a[sel].astype(np.float32), b[sel].astype(np.float32), m)
        np.testing.assert_array_equal(bits(one), bits(got[sel]))
    # Not everything is NaN: the sample lies in every function's domain.
    assert np.isfinite(got).mean() > 0.5


def test_forward_functions_equal_eoskit_eval(planetary_params):
    """P, c_s, T, s: the bits eoskit eval prints (%.9g round-trips a float)."""
    exe = program()
    if exe is None:
        pytest.skip("no eoskit program in this build (configure --disable-program)")
    init_all(planetary_params)
    mat, rho, u = states(50, seed=7)
    text = "".join("%d %.9g %.9g\n" % (m, r, e) for m, r, e in zip(mat, rho, u))
    params = planetary_params if eoskit.PLANETARY else gas_params()
    cmd = [exe, "eval"] + (["--params", params] if params else [])
    res = subprocess.run(cmd, input=text, capture_output=True, text=True, check=True)
    out = np.array([[float(x) for x in line.split()] for line in res.stdout.splitlines()])
    assert out.shape == (mat.size, 7)
    s = eoskit.entropy if eoskit.PLANETARY else eoskit.specific_entropy
    for k, f in zip(range(3, 7), (eoskit.pressure, eoskit.soundspeed, eoskit.temperature, s)):
        np.testing.assert_array_equal(bits(f(rho, u, mat)), bits(out[:, k].astype(np.float32)),
                                      err_msg=f.__name__)


def test_broadcasting():
    eoskit.init(materials=[0, 101] if eoskit.PLANETARY else None,
                params=None if eoskit.PLANETARY else gas_params())
    m = 101 if eoskit.PLANETARY else 0
    rho = np.array([[1000.], [2000.], [3000.]])
    u = np.array([1e5, 1e6, 2e6, 5e6])
    P = eoskit.pressure(rho, u, m)
    assert P.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            assert P[i, j] == eoskit.pressure(rho[i, 0], u[j], m)
    # An array of IDs broadcast against the states.
    if eoskit.PLANETARY:
        ids = np.array([0, 101, 0, 101])
        Pm = eoskit.pressure(rho, u, ids)
        assert Pm.shape == (3, 4)
        assert Pm[1, 2] == eoskit.pressure(2000., 2e6, 0)
        assert Pm[1, 3] == eoskit.pressure(2000., 5e6, 101)
    # Scalars in, a 0-d array out.
    p0 = eoskit.pressure(1000., 1e6, m)
    assert isinstance(p0, np.ndarray) and p0.shape == ()
    # Empty arrays.
    assert eoskit.pressure(np.empty((0, 3)), 1e6, m).shape == (0, 3)
    with pytest.raises(ValueError):
        eoskit.pressure(np.ones(3), np.ones(4), m)


def test_dtypes():
    eoskit.init(materials=[101] if eoskit.PLANETARY else None,
                params=None if eoskit.PLANETARY else gas_params())
    m = 101 if eoskit.PLANETARY else 0
    r64 = np.array([1500.3, 2700.7, 4000.1])
    u64 = np.array([1e5, 1.3e6, 7.7e6])
    p32 = eoskit.pressure(r64.astype(np.float32), u64.astype(np.float32), m)
    p64 = eoskit.pressure(r64, u64, m)
    assert p32.dtype == np.float32 and p64.dtype == np.float64
    # float64 inputs are rounded to float32 as in C; the result is the float32's, exactly.
    np.testing.assert_array_equal(p64, p32.astype(np.float64))
    # Mixed float32 / float64: float64 out.
    assert eoskit.pressure(r64.astype(np.float32), u64, m).dtype == np.float64
    # Integers and lists.
    np.testing.assert_array_equal(eoskit.pressure([1500, 2700], [100000, 1300000], m),
                                  eoskit.pressure(np.float32([1500, 2700]),
                                                  np.float32([1e5, 1.3e6]), m))
    # Beyond float range: +inf, as a C cast (no warning, no exception).
    np.testing.assert_array_equal(bits(eoskit.pressure(1e300, 1e6, m)),
                                  bits(eoskit.pressure(np.float32(np.inf), 1e6, m)))
    # Non-contiguous and reversed views.
    big = np.linspace(1000., 5000., 20)
    np.testing.assert_array_equal(eoskit.pressure(big[::-3], 2e6, m),
                                  eoskit.pressure(big[::-3].copy(), 2e6, m))
    with pytest.raises(TypeError, match="real numbers"):
        eoskit.pressure(np.array([1 + 2j]), 1e6, m)
    with pytest.raises(TypeError, match="real numbers"):
        eoskit.pressure(["a"], 1e6, m)
    with pytest.raises(TypeError, match="mat_id must be integers"):
        eoskit.pressure(1000., 1e6, float(m))


def test_error_not_initialised():
    with pytest.raises(eoskit.Error, match="not initialised") as e:
        eoskit.pressure(1., 1., 0)
    assert e.value.status == eoskit.EOS_ESTATE
    assert e.value.reason


def test_error_missing_parameter_file(tmp_path):
    missing = str(tmp_path / "missing.yml")
    with pytest.raises(eoskit.Error) as e:
        eoskit.init(params=missing)
    assert missing in str(e.value)
    assert e.value.status == eoskit.EOS_EFILE
    assert not eoskit.is_initialised()


def test_error_malformed_parameter_file(tmp_path):
    p = tmp_path / "broken.yml"
    p.write_text("EoS:\n  planetary_use_Til_iron: [1\n")
    with pytest.raises(eoskit.Error) as e:
        eoskit.init(params=str(p))
    assert str(p) in str(e.value)
    assert e.value.status == eoskit.EOS_EPARSE
    exe = program()
    if exe:  # the message is eoskit's own, as the program prints it
        res = subprocess.run([exe, "eval", "--params", str(p)], input="0 1 1\n",
                             capture_output=True, text=True)
        assert res.returncode != 0
        assert str(e.value) in res.stderr


def test_error_bad_parameter(tmp_path):
    p = tmp_path / "bad.yml"
    p.write_text("InternalUnitSystem:\n  UnitMass_in_cgs: -1\n")
    with pytest.raises(eoskit.Error) as e:
        eoskit.init(params=str(p))
    assert "UnitMass_in_cgs" in str(e.value)
    assert e.value.status in (eoskit.EOS_EINVAL, eoskit.EOS_EPARSE)


@pytest.mark.skipif(not eoskit.PLANETARY, reason="tables are planetary")
def test_error_missing_table(tmp_path):
    with pytest.raises(eoskit.Error) as e:
        eoskit.init(tables=str(tmp_path), materials=[301])
    assert e.value.status == eoskit.EOS_EFILE
    assert str(tmp_path) in str(e.value) or "SESAME" in str(e.value)


@pytest.mark.skipif(not eoskit.PLANETARY, reason="MaterialIDs are planetary")
def test_error_material_ids():
    eoskit.init(materials=[101])
    with pytest.raises(eoskit.Error, match="300: material not loaded") as e:
        eoskit.pressure(1000., 1e6, 300)
    assert e.value.status == eoskit.EOS_EMATERIAL
    with pytest.raises(eoskit.Error, match=r"mat_id\[2\] = 12345: no such MaterialID"):
        eoskit.pressure(1000., 1e6, [101, 101, 12345])
    with pytest.raises(eoskit.Error, match="no such MaterialID"):
        eoskit.pressure(1000., 1e6, -1)
    with pytest.raises(eoskit.Error, match="range of int"):
        eoskit.pressure(1000., 1e6, 2 ** 40)
    with pytest.raises(TypeError, match="mat_id .* is required"):
        eoskit.pressure(1000., 1e6)
    with pytest.raises(TypeError, match="MaterialIDs must be integers"):
        eoskit.init(materials=[101.5])


def test_error_other_arguments():
    with pytest.raises(ValueError, match="unknown quantity"):
        eoskit.internal_to_si("colour")
    with pytest.raises(eoskit.Error, match="set_num_threads"):
        eoskit.set_num_threads(-1)


def test_reinit_and_clean(planetary_params):
    init_all(planetary_params)
    m = IDS[-1]
    p1 = eoskit.pressure(1000., 1e6, m)
    init_all(planetary_params)  # again: cleans first
    assert eoskit.pressure(1000., 1e6, m) == p1
    eoskit.clean()
    with pytest.raises(eoskit.Error, match="not initialised"):
        eoskit.pressure(1000., 1e6, m)


def test_threads_give_the_same_bits(planetary_params):
    init_all(planetary_params)
    mat, rho, u = states(40000, seed=3)
    eoskit.set_num_threads(1)
    one = eoskit.soundspeed(rho, u, mat)
    eoskit.set_num_threads(4)
    four = eoskit.soundspeed(rho, u, mat)
    eoskit.set_num_threads(0)
    np.testing.assert_array_equal(bits(one), bits(four))
    # Several Python threads at once.
    results = [None] * 4

    def work(k):
        results[k] = eoskit.soundspeed(rho, u, mat)
    ts = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    for r in results:
        np.testing.assert_array_equal(bits(r), bits(one))


def test_gil_is_released(planetary_params):
    """Python code runs in another thread while a long evaluation is inside
    the C++ call (it could not if the GIL were held)."""
    init_all(planetary_params)
    m = IDS[-1]
    index = NAMES.index("internal_energy_from_pressure")
    eoskit.set_num_threads(1)
    n = 1 << 16
    while True:
        rho = np.full(n, 1000., np.float32)
        P = np.full(n, 1e9, np.float32)
        out = np.empty(n, np.float32)
        window, ticks = {}, []

        def call():
            window["t0"] = time.perf_counter()
            eoskit._eoskit._eval(index, rho, P, np.full(1, m, np.intc),
                                 np.empty(0, np.float32), out, True)
            window["t1"] = time.perf_counter()
        t = threading.Thread(target=call)
        t.start()
        while t.is_alive():
            ticks.append(time.perf_counter())
        t.join()
        if window["t1"] - window["t0"] > 0.05 or n >= 1 << 25:
            break
        n *= 4
    eoskit.set_num_threads(0)
    assert window["t1"] - window["t0"] > 0.05, "the call was too short to tell"
    inside = [x for x in ticks if window["t0"] < x < window["t1"]]
    assert len(inside) > 10


@pytest.mark.skipif(eoskit.PLANETARY, reason="the gas builds' refusal")
def test_planet_needs_the_planetary_build():
    with pytest.raises(eoskit.Error, match="planets need the planetary equation of state") as e:
        eoskit.planet(layer_1_material=101)
    assert e.value.status == eoskit.EOS_EINVAL
