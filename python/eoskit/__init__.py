# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit: SWIFT-style equations of state, from Python.

    import eoskit
    eoskit.init(tables="EoSTables", materials=[101, 300])   # planetary build
    P = eoskit.pressure(rho, u, mat_id)                     # NumPy arrays

Every function of the C API (doc/functions.md) is here under its SWIFT name
without the ``gas_`` prefix (``pressure`` etc. are short names of the
``*_from_internal_energy`` ones).  Arguments broadcast against each other
and against ``mat_id`` (a scalar or an array of MaterialIDs; the gas builds
take none), are evaluated in float32 as in C (float64 inputs are rounded to
float32) and come back as an array: float32 if every value argument is
float32, else float64 holding the float32 result exactly.  Values are in
the internal units of the parameter file (SI by default).  Failures raise
eoskit.Error with eoskit's message.

Tables: read_table(), inspect_table(), write_table() (SWIFT's HM80 and
SESAME-style text tables as NumPy arrays).  Planets: planet() (the profile
and particles of `eoskit planet`).  See doc/python.md.
"""
import collections

import numpy as np

from . import _eoskit
from ._eoskit import Error  # noqa: F401
from ._eoskit import (EOS_SUCCESS, EOS_FAILURE, EOS_EINVAL, EOS_EFILE,  # noqa: F401
                      EOS_EPARSE, EOS_EVERSION, EOS_ENOMEM, EOS_EMATERIAL, EOS_EDOM,
                      EOS_ENOCONV, EOS_ESTATE, clean, is_initialised, set_num_threads,
                      get_num_threads)

__all__ = ["Error", "init", "clean", "is_initialised", "info", "materials", "material_domain",
           "internal_to_si",
           "set_num_threads", "get_num_threads", "Material", "PLANETARY"]

PLANETARY = _eoskit.planetary

Material = collections.namedtuple(
    "Material", "id name family source loaded rho_ref u_ref")
Material.__doc__ = ("A material of the registry: rho_ref, u_ref (SI) is its reference state "
                    "once loaded.")

_QUANTITIES = ["mass", "length", "time", "velocity", "temperature", "density",
               "specific_energy", "pressure", "specific_entropy"]


def init(params=None, tables=None, materials=None, cache=None, verbose=False):
    """Initialises the equation of state, as eos_init_with_options() in C.

    params: SWIFT-style YAML parameter file (EoS: and InternalUnitSystem:),
    None for the defaults and SI units.  tables: folder where tables are
    found by their standard names.  materials: the MaterialIDs to build or
    load (only these; None: the EoS:planetary_use_* flags decide).  cache:
    folder of the HDF5 cache of prepared materials.  Calling init() again
    first cleans the previous state.  Raises eoskit.Error on failure.
    """
    if materials is not None:
        ids = np.atleast_1d(np.asarray(materials)).ravel()
        if ids.size and not np.issubdtype(ids.dtype, np.integer):
            raise TypeError("eoskit.init: MaterialIDs must be integers, got %r" % (materials,))
        materials = [int(m) for m in ids]
    _eoskit.init(params, tables, materials, cache, bool(verbose))


def info():
    """The build and the state: version, equation_of_state, adiabatic_index,
    hydro_dimension, initialised, units (cgs factors) and text (eos_print)."""
    return _eoskit.info()


def materials():
    """The material registry as a list of Material records."""
    return [Material(*m) for m in _eoskit.materials()]


def material_domain(mat_id):
    """The domain of a loaded material (internal units), a dict: rho_ref,
    u_ref (a typical state), rho and u (the (lo, hi) ranges eoskit's own
    checks draw states from), table_rho and table_u (the range of the
    material's table, None without one), clamp_rho and clamp_u (where the
    inverses clamp, None where they do not).  Raises eoskit.Error
    (EOS_EMATERIAL) for a material not loaded."""
    return _eoskit.material_domain(int(mat_id))


def internal_to_si(quantity):
    """Factor f with value_SI = f * value_internal, for one of: """ + ", ".join(_QUANTITIES)
    try:
        q = _QUANTITIES.index(quantity)
    except ValueError:
        raise ValueError("eoskit.internal_to_si: unknown quantity %r (expected one of %s)"
                         % (quantity, ", ".join(_QUANTITIES))) from None
    return _eoskit.internal_to_si(q)


_ARGS = {"rho_u": ("rho", "u"), "rho_entropy": ("rho", "s"), "rho_P": ("rho", "P"),
         "rho_T": ("rho", "T"), "P_T": ("P", "T"), "P_u": ("P", "u")}


def _values(name, arg, x):
    x = np.asarray(x)
    if x.dtype == np.float32 or x.dtype == np.float64 or np.issubdtype(x.dtype, np.integer) \
            or x.dtype == np.bool_ or x.dtype == np.float16:
        return x
    raise TypeError("eoskit.%s: %s must be real numbers, got dtype %s" % (name, arg, x.dtype))


def _mat_ids(name, mat_id):
    if mat_id is None:
        if PLANETARY:
            raise TypeError("eoskit.%s: mat_id (a MaterialID or an array of them) is required "
                            "in the planetary build" % name)
        mat_id = 0
    m = np.asarray(mat_id)
    if not np.issubdtype(m.dtype, np.integer):
        raise TypeError("eoskit.%s: mat_id must be integers, got dtype %s" % (name, m.dtype))
    if m.size and (m.min() < np.iinfo(np.int32).min or m.max() > np.iinfo(np.int32).max):
        raise _error(EOS_EMATERIAL, "eoskit.%s: mat_id out of the range of int" % name)
    return m


def _error(status, message):
    """eoskit.Error(message) with its status and reason, as the C++ side raises it."""
    e = Error(message)
    e.status = status
    e.reason = _eoskit.strerror(status)
    return e


def _evaluate(index, name, a, b, mat_id, hint=None, batch=True):
    n0, n1 = _ARGS[_FUNCTIONS[index][2]]
    a = _values(name, n0, a)
    b = _values(name, n1, b)
    m = _mat_ids(name, mat_id)
    arrays = [a, b, m] + ([] if hint is None else [_values(name, "rho_hint", hint)])
    shape = np.broadcast_shapes(*(x.shape for x in arrays))
    f32 = a.dtype == np.float32 and b.dtype == np.float32

    def flat(x, dtype):
        return np.ascontiguousarray(np.broadcast_to(x, shape), dtype=dtype).reshape(-1)

    with np.errstate(over="ignore"):  # float64 beyond float range: +-inf, as a C cast
        fa, fb = flat(a, np.float32), flat(b, np.float32)
        fh = np.empty(0, np.float32) if hint is None else flat(hint, np.float32)
    fm = m.astype(np.intc).reshape(-1) if m.size == 1 else flat(m, np.intc)
    out = np.empty(fa.size, np.float32)
    _eoskit._eval(index, fa, fb, fm, fh, out, batch)
    out = out.reshape(shape)
    return out if f32 else out.astype(np.float64)


_FUNCTIONS = _eoskit.functions()
_ALIASES = {"pressure_from_internal_energy": "pressure",
            "soundspeed_from_internal_energy": "soundspeed",
            "temperature_from_internal_energy": "temperature",
            "entropy_from_internal_energy": "entropy",
            "specific_entropy_from_internal_energy": "specific_entropy"}


def _make(index, swift_name, label, inputs):
    name = swift_name[len("gas_"):]
    n0, n1 = _ARGS[inputs]
    if inputs == "P_u":
        def f(P, u, mat_id=None, rho_hint=None):
            return _evaluate(index, name, P, u, mat_id, rho_hint)
        extra = (" rho_hint: a density near the answer (broadcast; None: the material's "
                 "reference density); the root nearest it is returned.")
    else:
        def f(a, b, mat_id=None):
            return _evaluate(index, name, a, b, mat_id)
        extra = ""
    f.__name__ = f.__qualname__ = name
    f.__doc__ = ("%s: %s(%s, %s, mat_id) -> array, the C function %s over NumPy arrays "
                 "(broadcast; float32 in C).%s" % (label, name, n0, n1, swift_name, extra))
    return f


from ._tables import (Table, TableDefect, read_table, inspect_table,  # noqa: E402
                      table_summary, write_table, sesame_table, hm80_table)
from ._planet import planet, Planet, DensityCheck  # noqa: E402

__all__ += ["Table", "TableDefect", "read_table", "inspect_table", "table_summary",
            "write_table", "sesame_table", "hm80_table", "planet", "Planet", "DensityCheck"]

for _i, (_swift, _label, _inputs) in enumerate(_FUNCTIONS):
    _f = _make(_i, _swift, _label, _inputs)
    globals()[_f.__name__] = _f
    __all__.append(_f.__name__)
    if _f.__name__ in _ALIASES:
        globals()[_ALIASES[_f.__name__]] = _f
        __all__.append(_ALIASES[_f.__name__])
del _i, _swift, _label, _inputs, _f
