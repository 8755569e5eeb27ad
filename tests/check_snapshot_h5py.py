#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit tests: opens an eoskit snapshot with h5py and checks that it has the
layout SWIFT users and swiftsimio expect (names, shapes and types of the
header, unit and dataset attributes).  Exit 77 (skip) without h5py/numpy."""
import sys

try:
    import h5py
    import numpy as np
except ImportError:
    print("h5py or numpy is not installed: skipped")
    sys.exit(77)

UNITS = ["Unit mass in cgs (U_M)", "Unit length in cgs (U_L)", "Unit time in cgs (U_t)",
         "Unit current in cgs (U_I)", "Unit temperature in cgs (U_T)"]
FIELDS = ["Coordinates", "Velocities", "Masses", "SmoothingLengths", "InternalEnergies",
          "ParticleIDs", "Densities", "Pressures", "Entropies", "Temperatures", "MaterialIDs",
          "OutOfTableFlags"]
DATASET_ATTRS = ["U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent",
                 "U_T exponent", "h-scale exponent", "a-scale exponent",
                 "Conversion factor to CGS (not including cosmological corrections)"]

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def text(value):
    return value.decode() if isinstance(value, (bytes, np.bytes_)) else str(value)


path = sys.argv[1]
with h5py.File(path, "r") as f:
    hdr = f["Header"].attrs
    check(hdr["Time"].shape == (1,), "Header/Time has shape %s" % (hdr["Time"].shape,))
    check(hdr["BoxSize"].shape == (3,), "Header/BoxSize shape")
    for name in ["NumPart_ThisFile", "NumPart_Total", "NumPart_Total_HighWord",
                 "Flag_Entropy_ICs"]:
        check(hdr[name].shape == (7,), "Header/%s has shape %s" % (name, hdr[name].shape))
        check(np.issubdtype(hdr[name].dtype, np.integer), "Header/%s is not integer" % name)
    check(hdr["NumPart_Total"].dtype == np.uint32, "NumPart_Total is not uint32")
    check(hdr["NumPart_ThisFile"].dtype == np.int64, "NumPart_ThisFile is not int64")
    check(hdr["NumFilesPerSnapshot"].shape == (1,) and hdr["NumFilesPerSnapshot"][0] == 1,
          "NumFilesPerSnapshot")
    check(hdr["Dimension"].shape == (1,), "Dimension shape")
    check(text(hdr["Code"]) == "eoskit", "Code is %r" % hdr["Code"])
    for name in ["RunName", "Code Version", "Equation of state", "Adiabatic index"]:
        check(name in hdr and text(hdr[name]) != "", "Header/%s missing" % name)
    n = int(hdr["NumPart_Total"][0]) + (int(hdr["NumPart_Total_HighWord"][0]) << 32)

    units = f["Units"].attrs
    check(sorted(units.keys()) == sorted(UNITS), "Units attributes are %s" % list(units.keys()))
    for name in UNITS:
        check(units[name].shape == (1,) and units[name][0] > 0, "Units/%s" % name)

    gas = f["PartType0"]
    for name in FIELDS:
        check(name in gas, "PartType0/%s missing" % name)
        if name not in gas:
            continue
        d = gas[name]
        want = (n, 3) if name in ("Coordinates", "Velocities") else (n,)
        check(d.shape == want, "PartType0/%s has shape %s, expected %s" % (name, d.shape, want))
        for a in DATASET_ATTRS:
            check(a in d.attrs and d.attrs[a].shape == (1,), "PartType0/%s: %s" % (name, a))
        check(text(d.attrs["Description"]) != "", "PartType0/%s: Description" % name)
        # What swiftsimio does with them: exponents as numbers, descriptions as bytes.
        d.attrs["Description"].decode("utf-8")
        float(d.attrs["U_L exponent"][0])
    check(np.all(gas["Masses"][:] > 0), "Masses not positive")
    check(len(np.unique(gas["ParticleIDs"][:])) == n, "ParticleIDs not unique")
    velocity_cgs = units["Unit length in cgs (U_L)"][0] / units["Unit time in cgs (U_t)"][0]
    factor = gas["Velocities"].attrs[DATASET_ATTRS[-1]][0]
    check(abs(factor / velocity_cgs - 1) < 1e-12, "Velocities conversion factor %g" % factor)

    params = f["Parameters"].attrs
    check(len(params) > 0 and all(":" in k for k in params.keys()),
          "Parameters keys are not Section:key: %s" % list(params.keys()))

for what in failures:
    print("FAIL: " + what)
print("%s: %d problems" % (path, len(failures)))
sys.exit(1 if failures else 0)
