# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit.planet(): a planet's hydrostatic profile (and particles) as NumPy
arrays, by the code of `eoskit planet` (doc/planets.md, doc/python.md)."""
import collections
import os

from . import _eoskit
from ._eoskit import EOS_EINVAL

__all__ = ["planet", "Planet", "DensityCheck"]

DensityCheck = collections.namedtuple(
    "DensityCheck", "layer mat_id count median p95 interior_count interior_median "
                    "interior_p95 interior_bias")
DensityCheck.__doc__ = (
    "The SPH density of one layer's particles against the profile, |rho_SPH / rho - 1| "
    "(what `eoskit planet --check` prints): over all particles and over the interior "
    "ones (interior_bias: the signed median); layer counts from 0 at the centre.")

_PROFILE = ("r", "m", "rho", "P", "T", "u", "s", "mat_id", "layer")


class Planet:
    """A solved planet, SI units.

    Profile rows from the centre out (a layer boundary appears twice, the
    inner then the outer material): r, m (enclosed), rho, P, T, u, s
    (float64 arrays), mat_id, layer (int32; layer 0 is the centre).
    Solved values: mass, radius, layer_radius and layer_mass (lists, from
    the centre out; a layer's own mass), P_c, T_c, rho_c,
    moment_of_inertia_factor, solved_for ("R_1 given M and R", ...),
    layers (each layer's material and T-rho relation, described),
    integrations, steps, tolerance, name.
    particles: None, or a dict of arrays x (N, 3; centred on the origin),
    m, h, rho, u, P, T, s, mat_id, layer and num_shells.
    density_check: a list of DensityCheck (check=True).
    """

    def __init__(self, d):
        for k, v in d.items():
            if k == "density_check":
                v = [DensityCheck(*e) for e in v]
            setattr(self, k, v)

    def __repr__(self):
        return ("eoskit.Planet(%r: M = %.7g kg, R = %.7g m, %d layers, %d rows%s)"
                % (self.name, self.mass, self.radius, len(self.layer_radius), self.r.size,
                   ", %d particles" % self.particles["m"].size if self.particles else ""))


def _text(key, v):
    """A key's value as the text a YAML file would hold."""
    if isinstance(v, bool):
        raise TypeError("eoskit.planet: %s = %r (expected a number or a string)" % (key, v))
    if isinstance(v, (int, float)) or hasattr(v, "dtype"):
        return repr(float(v)) if not float(v).is_integer() or abs(float(v)) >= 1e16 \
            else str(int(v))
    if isinstance(v, str):
        return v
    raise TypeError("eoskit.planet: %s = %r (expected a number or a string such as "
                    "'1 M_earth')" % (key, v))


def planet(file=None, *, tables=None, particles=None, seed=None, resolution_eta=None,
           check=False, init=True, **keys):
    """Solves a planet, as `eoskit planet FILE` does, and returns a Planet.

    file: a planet file (YAML with a Planet: section; its EoS: and
    InternalUnitSystem: sections are the parameter file of the EoS), or
    None.  keys: the Planet: keys of doc/planets.md (layer_1_material=
    'Til_iron' or 100, layer_1_T_rho='power=2', mass='1 M_earth' or a
    number in SI, radius=..., surface_pressure=1e5, surface_temperature=500,
    moment_of_inertia_factor, tolerance, profile_points, name ...); they
    replace the file's (or make the whole planet without a file).
    particles: the number of particles (None: the file's Particles:number,
    0: none), placed as eoskit planet places them, with seed and
    resolution_eta (None: the file's, default 1 and 1.2348).
    check: also the SPH density error of the particles (eoskit planet
    --check).  tables: the folder of the EoS tables (None: the file's
    EoS:table_directory).  init: initialise the EoS with the file and the
    planet's MaterialIDs first, as eoskit planet does (this replaces an
    earlier eoskit.init(); afterwards eoskit's functions work on the
    planet's materials); False: use the EoS as initialised.  Errors raise
    eoskit.Error naming the file (or eoskit.planet()), the key and the layer.
    """
    if not _eoskit.planetary:
        raise _planet_error()
    if file is None and not keys:
        raise TypeError("eoskit.planet: give a planet file, or the Planet: keys "
                        "(layer_1_material=..., layer_1_T_rho=..., surface_pressure=..., ...)")
    n = -1
    if particles is not None:
        n = int(particles)
        if n < 0 or n != particles:
            raise ValueError("eoskit.planet: particles = %r (expected a whole number >= 0)"
                             % (particles,))
    pairs = [("Planet:" + k, _text(k, v)) for k, v in keys.items()]
    if file is None and "name" not in keys:
        pairs.append(("Planet:name", "planet"))
    extra = [(k, v) for k, v in (("seed", seed), ("resolution_eta", resolution_eta))
             if v is not None]
    if extra and n != 0:
        pairs += [("Particles:" + k, _text(k, v)) for k, v in extra]
        if n > 0:
            pairs.append(("Particles:number", str(n)))
    d = _eoskit._planet(None if file is None else os.fspath(file), pairs,
                        None if tables is None else os.fspath(tables), n, bool(init),
                        bool(check))
    return Planet(d)


def _planet_error():
    from . import _error
    return _error(EOS_EINVAL, "eoskit.planet: planets need the planetary equation of state "
                              "(MaterialIDs); this eoskit is built with " +
                  _eoskit.info()["equation_of_state"] +
                  ": reconfigure with --with-equation-of-state=planetary")

