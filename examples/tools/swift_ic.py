# SPDX-License-Identifier: LGPL-3.0-or-later
"""Shared helpers for the eoskit examples: SWIFT-format initial conditions,
snapshot reading, lattices and the SPH density of a lattice.

Written for /usr/bin/python3 with Debian's python3-numpy and python3-h5py.
The IC layout is what src/io/ic_reader.cpp reads (doc/hdf5_io.md):
/Header BoxSize, NumPart_Total, NumPart_Total_HighWord, Flag_Entropy_ICs,
Dimension, Time, Periodic, NumFilesPerSnapshot; optional /Units (cgs);
/PartType0 Coordinates, Velocities (N x 3), Masses, SmoothingLength,
InternalEnergy, ParticleIDs, MaterialIDs (N).
"""
import math

import h5py
import numpy as np

SI_UNITS_CGS = {  # the five /Units attributes for SI (what eoskit uses by default)
    "Unit mass in cgs (U_M)": 1000.0,
    "Unit length in cgs (U_L)": 100.0,
    "Unit time in cgs (U_t)": 1.0,
    "Unit current in cgs (U_I)": 1.0,
    "Unit temperature in cgs (U_T)": 1.0,
}

# SWIFT's kernel_gamma and normalisation of the Wendland C2 kernel
# (src/sph/kernel.hpp): W(r, h) = C / H^d * w(r / H), H = gamma h.
WENDLAND_GAMMA = {1: 1.620185, 2: 1.897367, 3: 1.936492}
WENDLAND_NORM = {1: 5.0 / 4.0, 2: 7.0 / math.pi, 3: 21.0 / (2.0 * math.pi)}
ETA = 1.2348  # SPH:resolution_eta default


def resolution_eta(params_path, default=ETA):
    """SPH:resolution_eta of a SWIFT-style parameter file (the default if absent)."""
    section = None
    with open(params_path) as f:
        for line in f:
            line = line.split("#", 1)[0].rstrip()
            if not line.strip():
                continue
            if not line[0].isspace():
                section = line.strip().rstrip(":")
            elif section == "SPH" and line.strip().startswith("resolution_eta:"):
                return float(line.split(":", 1)[1])
    return default


def wendland_c2(r, h, dim):
    """W(r, h) of the driver's Wendland C2 kernel in `dim` dimensions."""
    H = WENDLAND_GAMMA[dim] * h
    x = np.minimum(np.asarray(r, dtype=float) / H, 1.0)
    y = 1.0 - x
    if dim == 1:
        w = y ** 3 * (1.0 + 3.0 * x)
    else:
        w = y ** 4 * (1.0 + 4.0 * x)
    return WENDLAND_NORM[dim] / H ** dim * w


def lattice_density_factor(dim, eta=ETA):
    """F such that the SPH density of a perfect cubic lattice of spacing a and
    particle mass m is F m / a^dim, with h solved self-consistently to
    h = eta (m / rho)^(1/dim) as the driver does.  F > 1 is the kernel's
    self-contribution bias (about 2 % in 3D, Dehnen & Aly 2012).  Giving the
    particles m = rho_target a^dim / F makes the SPH density equal rho_target."""
    n = int(math.ceil(WENDLAND_GAMMA[dim] * eta)) + 1  # index offsets beyond H / a
    rng = np.arange(-n, n + 1, dtype=float)
    grids = np.meshgrid(*([rng] * dim), indexing="ij")
    r = np.sqrt(sum(g ** 2 for g in grids)).ravel()
    F = 1.0
    for _ in range(100):
        h = eta * F ** (-1.0 / dim)  # in units of a
        F_new = float(np.sum(wendland_c2(r, h, dim)))
        if abs(F_new - F) < 1e-13:
            break
        F = F_new
    return F


def jittered_lattice_density_factor(offsets, dim, eta=ETA, reach=None):
    """Like lattice_density_factor, for a periodic block of a displaced lattice:
    offsets[i, j, k, :dim] are the displacements (units of the spacing) of the
    cell-centred points; returns the mean over the points of rho_SPH a^d / m,
    h solved self-consistently per point (fixed point, as the driver's h)."""
    if reach is None:  # index offsets beyond H / a plus the displacement
        reach = int(math.ceil(WENDLAND_GAMMA[dim] * eta)) + 1
    shape = offsets.shape[:dim]
    base = np.stack(np.meshgrid(*[np.arange(n, dtype=float) for n in shape], indexing="ij"),
                    axis=-1)
    pos = base + offsets[..., :dim]
    rng = range(-reach, reach + 1)
    shifts = np.array(np.meshgrid(*([list(rng)] * dim), indexing="ij")).reshape(dim, -1).T
    dists = []
    for sh in shifts:
        # the point at index i + sh (periodic), in the frame of point i
        other = base + sh + np.roll(offsets[..., :dim], shift=tuple(-sh),
                                    axis=tuple(range(dim)))
        dists.append(np.sqrt(np.sum((other - pos) ** 2, axis=-1)))
    dists = np.stack(dists)
    F = np.full(shape, lattice_density_factor(dim, eta))
    for _ in range(30):
        h = eta * F ** (-1.0 / dim)
        F_new = np.sum(wendland_c2(dists, h[None, ...], dim), axis=0)
        if np.max(np.abs(F_new - F)) < 1e-10:
            break
        F = F_new
    return float(np.mean(F))


def cubic_lattice(x0, nx, nt, a, dim, jitter=0.0, rng=None, return_offsets=False):
    """Cell-centred cubic lattice: nx cells along x from x0, nt across (for
    dim >= 2), spacing a.  jitter > 0 displaces every coordinate by
    jitter * a * U(-1/2, 1/2) in the active dimensions.  return_offsets: also
    return the displacements / a as an (nx, nt', nt'', 3) array."""
    ix = np.arange(nx)
    it = np.arange(nt) if dim >= 2 else np.array([0])
    iz = np.arange(nt) if dim >= 3 else np.array([0])
    I, J, K = np.meshgrid(ix, it, iz, indexing="ij")
    pos = np.zeros((I.size, 3))
    pos[:, 0] = x0 + (I.ravel() + 0.5) * a
    if dim >= 2:
        pos[:, 1] = (J.ravel() + 0.5) * a
    if dim >= 3:
        pos[:, 2] = (K.ravel() + 0.5) * a
    offsets = np.zeros((I.size, 3))
    if jitter > 0.0:
        if rng is None:
            rng = np.random.default_rng(1)
        offsets[:, :dim] = jitter * (rng.random((I.size, dim)) - 0.5)
        pos += a * offsets
    if return_offsets:
        return pos, offsets.reshape(I.shape + (3,))
    return pos


def write_ics(path, pos, vel, mass, h, u, mat_ids, box, dim, periodic=True, ids=None,
              time=0.0, si_units=True):
    """Writes SWIFT-format ICs (internal energies, Flag_Entropy_ICs = 0)."""
    N = len(pos)
    box = np.broadcast_to(np.asarray(box, dtype=float), (3,)).copy()
    if ids is None:
        ids = np.arange(1, N + 1, dtype=np.int64)
    with h5py.File(path, "w") as f:
        hd = f.create_group("Header")
        hd.attrs["BoxSize"] = box
        hd.attrs["NumPart_Total"] = np.array([N, 0, 0, 0, 0, 0, 0], dtype=np.uint32)
        hd.attrs["NumPart_Total_HighWord"] = np.array(
            [N >> 32, 0, 0, 0, 0, 0, 0], dtype=np.uint32)
        hd.attrs["NumPart_ThisFile"] = np.array([N, 0, 0, 0, 0, 0, 0], dtype=np.int64)
        hd.attrs["Flag_Entropy_ICs"] = np.zeros(7, dtype=np.int32)
        hd.attrs["NumFilesPerSnapshot"] = np.array([1], dtype=np.int32)
        hd.attrs["Dimension"] = np.array([dim], dtype=np.int32)
        hd.attrs["Time"] = np.array([time], dtype=np.float64)
        hd.attrs["Periodic"] = np.array([1 if periodic else 0], dtype=np.int32)
        hd.attrs["MassTable"] = np.zeros(7, dtype=np.float64)
        if si_units:
            un = f.create_group("Units")
            for k, v in SI_UNITS_CGS.items():
                un.attrs[k] = np.array([v])
        g = f.create_group("PartType0")
        g.create_dataset("Coordinates", data=np.asarray(pos, dtype=np.float64))
        g.create_dataset("Velocities", data=np.asarray(vel, dtype=np.float64))
        g.create_dataset("Masses", data=np.broadcast_to(mass, (N,)).astype(np.float64))
        g.create_dataset("SmoothingLength", data=np.broadcast_to(h, (N,)).astype(np.float64))
        g.create_dataset("InternalEnergy", data=np.broadcast_to(u, (N,)).astype(np.float64))
        g.create_dataset("ParticleIDs", data=np.asarray(ids, dtype=np.int64))
        g.create_dataset("MaterialIDs", data=np.broadcast_to(mat_ids, (N,)).astype(np.int32))


def read_snapshot(path):
    """Returns a dict of the gas fields of an eoskit (or SWIFT) snapshot, plus
    'time', 'box', 'dim'."""
    out = {}
    with h5py.File(path, "r") as f:
        hd = f["Header"].attrs
        out["time"] = float(np.ravel(hd["Time"])[0])
        out["box"] = np.ravel(hd["BoxSize"]).astype(float)
        out["dim"] = int(np.ravel(hd["Dimension"])[0]) if "Dimension" in hd else 3
        for name, ds in f["PartType0"].items():
            out[name] = ds[...]
    return out
