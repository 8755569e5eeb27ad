#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit tests: opens an eoskit snapshot with h5py and checks that it has the
layout SWIFT users and swiftsimio expect (names, shapes and types of the
header, unit and dataset attributes; the groups and attributes swiftsimio's
metadata reader takes from a SWIFT snapshot, read the way it reads them).
    check_snapshot_h5py.py SNAPSHOT [--run]
--run: the snapshot was written by `eoskit sph`, so it also has the run's
/HydroScheme and /Policy.  Exit 77 (skip) without h5py/numpy."""
import sys
from datetime import datetime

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
# Groups of a SWIFT snapshot (swiftsimio's metadata_fields_to_read and the rest).
GROUPS = ["Code", "Cosmology", "Header", "InternalCodeUnits", "Parameters", "SubgridScheme",
          "UnusedParameters", "PhysicalConstants/CGS", "PhysicalConstants/InternalUnits",
          "RecordingTriggers", "SubgridScheme/NamedColumns", "Units", "PartType0"]
RUN_GROUPS = ["HydroScheme", "Policy"]
# What swiftsimio's code_info, compiler_info and library_info decode.
CODE_STRINGS = ["Code", "Git Branch", "Git Revision", "Git Date", "Compiler Name",
                "Compiler Version", "MPI library", "FFTW library version",
                "GSL library version", "HDF5 library version"]

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def text(value):
    return value.decode() if isinstance(value, (bytes, np.bytes_)) else str(value)


path = sys.argv[1]
run = "--run" in sys.argv[2:]
with h5py.File(path, "r") as f:
    for name in GROUPS + (RUN_GROUPS if run else []):
        check(name in f and isinstance(f[name], h5py.Group), "group /%s missing" % name)
    check(f.get("GasParticles", getlink=True).__class__ is h5py.SoftLink
          and f["GasParticles"] == f["PartType0"], "/GasParticles is not a link to /PartType0")
    code = f["Code"].attrs
    for name in CODE_STRINGS:
        check(name in code and code[name].decode("utf-8") != "", "Code/%s missing" % name)
    check(code["Code"].decode() == "eoskit", "Code/Code is %r" % code["Code"])
    check(dict(f["InternalCodeUnits"].attrs) == dict(f["Units"].attrs),
          "InternalCodeUnits differ from Units")
    for name in ["newton_G", "boltzmann_k", "proton_mass", "earth_mass"]:
        cgs = f["PhysicalConstants/CGS"].attrs[name][0]
        internal = f["PhysicalConstants/InternalUnits"].attrs[name][0]
        check(cgs > 0 and internal > 0, "PhysicalConstants/%s" % name)
    g_cgs = f["PhysicalConstants/CGS"].attrs["newton_G"][0]
    u = f["Units"].attrs
    g_internal = g_cgs * u["Unit mass in cgs (U_M)"][0] * u["Unit time in cgs (U_t)"][0] ** 2 \
        / u["Unit length in cgs (U_L)"][0] ** 3
    check(abs(f["PhysicalConstants/InternalUnits"].attrs["newton_G"][0] / g_internal - 1) < 1e-12,
          "PhysicalConstants/InternalUnits/newton_G is not G in the internal units")
    for name in ["Chemistry Model", "Cooling Model", "Entropy floor", "Feedback Model", "Tracers"]:
        check(f["SubgridScheme"].attrs[name].decode() == "None", "SubgridScheme/%s" % name)
    if run:
        hs = f["HydroScheme"].attrs
        # swiftsimio's hydro_info, as it formats them; gas_gamma from "Adiabatic index".
        info = "%s\n%s in %dD\n eta = %4.2f (%4.2f neighbours)\n CFL = %4.2f" % (
            hs["Scheme"].decode("utf-8"), hs["Kernel function"].decode("utf-8"),
            int(hs["Dimension"][0]), hs["Kernel eta"][0], hs["Kernel target N_ngb"][0],
            hs["CFL parameter"][0])
        check(int(hs["Dimension"][0]) in (1, 2, 3), "HydroScheme/Dimension: " + info)
        check(float(hs["Adiabatic index"][0]) > 1, "HydroScheme/Adiabatic index")
        for name in ["Alpha viscosity", "Beta viscosity", "Kernel gamma",
                     "Smoothing length tolerance", "Maximal smoothing length [internal units]"]:
            check(name in hs and hs[name].shape == (1,), "HydroScheme/%s" % name)
        pol = f["Policy"].attrs
        check(pol["hydro"][0] == 1, "Policy/hydro is not 1")
        check(("GravityScheme" in f) == (pol["self gravity"][0] == 1),
              "GravityScheme present without Policy/self gravity or the reverse")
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
    # swiftsimio: present_groups from CanHaveTypes; the date as it parses it.
    check(list(np.where(hdr["CanHaveTypes"] != 0)[0]) == [0], "CanHaveTypes is %s"
          % hdr["CanHaveTypes"])
    check(hdr["TotalNumberOfParticles"][0] == n and hdr["TotalNumberOfParticles"].shape == (7,),
          "Header/TotalNumberOfParticles")
    check(hdr["OutputType"].decode() == "FullVolume", "OutputType")
    try:
        datetime.strptime(hdr["SnapshotDate"].decode("utf-8"), "%H:%M:%S %Y-%m-%d %Z")
    except ValueError as e:
        check(False, "SnapshotDate: %s" % e)
    names = [x.decode() for x in f["Header/PartTypeNames"][...]]
    check(names[:1] == ["Gas"] and len(names) == 7, "Header/PartTypeNames %s" % names)
    for name in ["SelectOutput", "System", "ThisFile", "TimeBase_dt", "Shift",
                 "InitialMassTable", "Virtual"]:
        check(name in hdr, "Header/%s missing" % name)

    units = f["Units"].attrs
    check(sorted(units.keys()) == sorted(UNITS), "Units attributes are %s" % list(units.keys()))
    for name in UNITS:
        check(units[name].shape == (1,) and units[name][0] > 0, "Units/%s" % name)

    gas = f["PartType0"]
    check(gas.attrs["NumberOfParticles"][0] == n and gas.attrs["TotalNumberOfParticles"][0] == n,
          "PartType0/NumberOfParticles")
    check(gas.attrs["NumberOfFields"][0] == len(gas.keys()), "PartType0/NumberOfFields")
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
        expr = text(d.attrs["Expression for physical CGS units"])
        check(("[ " in expr) and expr.rstrip().endswith("]"),
              "PartType0/%s: Expression for physical CGS units %r" % (name, expr))
        check(text(d.attrs["Lossy compression filter"]) == "None", "PartType0/%s: lossy" % name)
        for a in ["Property can be converted to comoving", "Value stored as physical"]:
            check(d.attrs[a].dtype == np.uint8 and d.attrs[a].shape == (1,),
                  "PartType0/%s: %s" % (name, a))
        # What swiftsimio does with them: exponents as numbers, descriptions as bytes.
        d.attrs["Description"].decode("utf-8")
        float(d.attrs["U_L exponent"][0])
    check(np.all(gas["Masses"][:] > 0), "Masses not positive")
    check(len(np.unique(gas["ParticleIDs"][:])) == n, "ParticleIDs not unique")
    velocity_cgs = units["Unit length in cgs (U_L)"][0] / units["Unit time in cgs (U_t)"][0]
    factor = gas["Velocities"].attrs[DATASET_ATTRS[-1]][0]
    check(abs(factor / velocity_cgs - 1) < 1e-12, "Velocities conversion factor %g" % factor)

    if run and text(hdr["Equation of state"]) == "ideal-gas":
        # Entropies are SWIFT's A = P / rho^gamma in the gas builds (as labelled).
        gamma = float(f["HydroScheme"].attrs["Adiabatic index"][0])
        a = gas["Pressures"][:] / gas["Densities"][:] ** gamma
        rel = np.max(np.abs(gas["Entropies"][:] / a - 1))
        check(rel < 1e-5, "Entropies are not P / rho^gamma (max relative difference %g)" % rel)

    # /Cells as swiftsimio's SWIFTMask reads it: Counts, OffsetsInFile, Centres,
    # Min/MaxPositions and Meta-data size; a region selects cells, and the rows of
    # those cells must hold every particle inside the region.
    cells = f["Cells"]
    meta = cells["Meta-data"].attrs
    nr = int(meta["nr_cells"][0])
    check(meta["dimension"].dtype == np.int32 and meta["dimension"].shape == (3,)
          and int(np.prod(meta["dimension"])) == nr, "Cells/Meta-data dimension, nr_cells")
    check(meta["size"].shape == (3,) and np.all(meta["size"] > 0), "Cells/Meta-data size")
    counts = cells["Counts/PartType0"][:]
    offsets = cells["OffsetsInFile/PartType0"][:]
    check(counts.dtype == np.int64 and offsets.dtype == np.int64 and counts.shape == (nr,),
          "Cells Counts/OffsetsInFile types")
    check(cells["Files/PartType0"].shape == (nr,) and cells["Centres"].shape == (nr, 3),
          "Cells Files/Centres shapes")
    check(counts.sum() == n and np.array_equal(offsets, np.concatenate([[0], np.cumsum(counts)[:-1]])),
          "Cells counts do not sum to the particles or offsets are not their prefix sums")
    x = gas["Coordinates"][:]
    lo_c, hi_c = cells["MinPositions/PartType0"][:], cells["MaxPositions/PartType0"][:]
    centres, size = cells["Centres"][:], meta["size"]
    lo_c = np.where(centres - 0.5 * size < lo_c, centres - 0.5 * size, lo_c)
    hi_c = np.where(centres + 0.5 * size > hi_c, centres + 0.5 * size, hi_c)
    span = x.max(axis=0) - x.min(axis=0)
    r_lo, r_hi = x.min(axis=0) + 0.3 * span, x.min(axis=0) + 0.6 * span
    picked = np.all((hi_c >= r_lo) & (lo_c <= r_hi), axis=1) & (counts > 0)
    rows = np.zeros(n, dtype=bool)
    for k in np.where(picked)[0]:
        rows[offsets[k]:offsets[k] + counts[k]] = True
    inside = np.all((x >= r_lo) & (x <= r_hi), axis=1)
    check(np.all(rows[inside]), "a region's particles are not in the rows of its cells")
    check(rows.sum() < n or nr == 1, "the region selected every particle")

    params = f["Parameters"].attrs
    # The built-in demo of `eoskit sph` runs without a parameter file.
    check((run or len(params) > 0) and all(":" in k for k in params.keys()),
          "Parameters keys are not Section:key: %s" % list(params.keys()))

for what in failures:
    print("FAIL: " + what)
print("%s: %d problems" % (path, len(failures)))
sys.exit(1 if failures else 0)
