# SPDX-License-Identifier: LGPL-3.0-or-later
"""eoskit's table tools: SWIFT's planetary text tables as NumPy arrays.

read_table() reads an HM80 or a SESAME-style table (SESAME, SS08, AQUA,
CMS19, CD21, ANEOS and custom tables are all SESAME-style) with eoskit's
reader, inspect_table() runs eoskit's table checks (tables::inspect_*), and
write_table() writes a table from arrays in SWIFT's format, numbers in their
shortest round-trip form: write -> read gives the same arrays bit for bit.
See doc/python.md and doc/tables.md.
"""
import collections
import os
import time

import numpy as np

from . import _eoskit
from ._eoskit import Error, EOS_EFILE, EOS_EINVAL, EOS_EPARSE

__all__ = ["Table", "TableDefect", "read_table", "inspect_table", "table_summary",
           "write_table", "sesame_table", "hm80_table"]

TableDefect = collections.namedtuple(
    "TableDefect", "kind description count of unit i_rho i_T")
TableDefect.__doc__ = (
    "One kind of defect found by eoskit's table check: kind is the field of "
    "tables::TableDefects ('P_non_positive', ...), description says what it is, count how "
    "many of `of` values / entries / steps / rows (unit) show it, (i_rho, i_T) the first one "
    "(i_T is i_u for HM80, the upper point of a step; None where a kind has no column).")

_HEADER_LINES = {11: "HM80", 12: "SESAME"}


def _error(status, message):
    e = Error(message)
    e.status = status
    e.reason = _eoskit.strerror(status)
    return e


class Table:
    """A planetary EoS table as eoskit reads it, in SI units and float64.

    format 'SESAME' (SESAME-style): rho (num_rho,), T (num_T,) and u, P, c, s
    of shape (num_rho, num_T), index [i_rho, i_T].  The placeholder rho = 0
    and T = 0 entries most files start with are kept, as eoskit's reader
    keeps them.

    format 'HM80': the grid limits log_rho_min/max, log_u_min/max (natural
    logs, both endpoints on the grid), log_rho_step, log_u_step, the axes
    log_rho, log_u (log_min + i * step, as SWIFT computes them), rho, u
    (their exponentials), and P, T of shape (num_rho, num_u), index
    [i_rho, i_u].

    Both: path (the file read, or None), version_date (YYYYMMDD).
    """

    def __init__(self, format, version_date, path=None, **arrays):
        self.format = format
        self.version_date = int(version_date)
        self.path = path
        for k, v in arrays.items():
            setattr(self, k, v)
        if format == "HM80":
            self.log_rho_step = (self.log_rho_max - self.log_rho_min) / (self.P.shape[0] - 1)
            self.log_u_step = (self.log_u_max - self.log_u_min) / (self.P.shape[1] - 1)
            self.log_rho = self.log_rho_min + np.arange(self.P.shape[0]) * self.log_rho_step
            self.log_u = self.log_u_min + np.arange(self.P.shape[1]) * self.log_u_step
            self.rho = np.exp(self.log_rho)
            self.u = np.exp(self.log_u)

    @property
    def shape(self):
        """(num_rho, num_T), or (num_rho, num_u) for HM80."""
        return self.P.shape

    def inspect(self):
        """inspect_table(self)."""
        return inspect_table(self)

    def summary(self):
        """table_summary(self)."""
        return table_summary(self)

    def write(self, path, material=None):
        """write_table(path, self, material)."""
        write_table(path, self, material)

    def __repr__(self):
        return "eoskit.Table(%s, %d x %d, version_date %d%s)" % (
            self.format, self.shape[0], self.shape[1], self.version_date,
            ", " + repr(self.path) if self.path else "")


def _detect(path):
    """'HM80' or 'SESAME' from the number of '#' lines the file starts with."""
    try:
        with open(path, "rb") as f:
            n = 0
            while n <= 12:  # at most 13 lines of at most 64 KiB: never the whole file
                line = f.readline(1 << 16)
                if not line.lstrip(b"\xef\xbb\xbf \t").startswith(b"#"):
                    break
                n += 1
    except OSError as e:
        raise _error(EOS_EFILE, "eoskit.read_table: cannot open '%s' (%s)"
                     % (path, e.strerror or e)) from None
    if n not in _HEADER_LINES:
        raise _error(EOS_EPARSE, "eoskit.read_table: '%s' starts with %d '#' header lines: "
                     "neither an HM80 table (11) nor a SESAME-style table (12); "
                     "format='HM80' or 'SESAME' reads it with that reader and its message"
                     % (path, n))
    return _HEADER_LINES[n]


def _format(format, where):
    f = str(format).upper()
    if f not in ("HM80", "SESAME"):
        raise ValueError("%s: format %r (expected 'SESAME' for SESAME-style tables, SESAME, "
                         "SS08, AQUA, CMS19, CD21, ANEOS, custom; 'HM80'; or None to tell "
                         "from the file)" % (where, format))
    return f


def read_table(path, format=None, version_date=0):
    """Reads an HM80 or SESAME-style table file into a Table of NumPy arrays.

    format: 'SESAME', 'HM80' or None (told from the 11 or 12 '#' header
    lines).  version_date: 0 accepts any, else the file's must match
    (EOS_EVERSION).  A malformed file raises eoskit.Error with the reader's
    message (file, line, what was found and expected).
    """
    path = os.fspath(path)
    f = _detect(path) if format is None else _format(format, "eoskit.read_table")
    if f == "HM80":
        d = _eoskit._read_hm80(path, int(version_date))
        return Table("HM80", d["version_date"], d["path"], log_rho_min=d["log_rho_min"],
                     log_rho_max=d["log_rho_max"], log_u_min=d["log_u_min"],
                     log_u_max=d["log_u_max"], P=d["P"], T=d["T"])
    d = _eoskit._read_sesame(path, int(version_date))
    return Table("SESAME", d["version_date"], d["path"], rho=d["rho"], T=d["T"], u=d["u"],
                 P=d["P"], c=d["c"], s=d["s"])


def _array(where, name, x, ndim):
    a = np.asarray(x)
    if not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
        raise TypeError("%s: %s must be real numbers, got dtype %s" % (where, name, a.dtype))
    if a.ndim != ndim:
        raise _error(EOS_EINVAL, "%s: %s has %d dimensions (expected %d)"
                     % (where, name, a.ndim, ndim))
    return np.ascontiguousarray(a, dtype=np.float64)


def sesame_table(rho, T, u, P, c, s, version_date=None):
    """A SESAME-style Table from arrays: rho (num_rho,), T (num_T,) and u, P,
    c, s of shape (num_rho, num_T) (SI: kg/m^3, K, J/kg, Pa, m/s, J/K/kg).
    version_date: YYYYMMDD (default: today, UTC)."""
    w = "eoskit.sesame_table"
    rho, T = _array(w, "rho", rho, 1), _array(w, "T", T, 1)
    cols = {}
    for name, x in (("u", u), ("P", P), ("c", c), ("s", s)):
        a = _array(w, name, x, 2)
        if a.shape != (rho.size, T.size):
            raise _error(EOS_EINVAL, "%s: %s has shape %s (expected (num_rho, num_T) = (%d, %d))"
                         % (w, name, a.shape, rho.size, T.size))
        cols[name] = a
    return Table("SESAME", _date(version_date), None, rho=rho, T=T, **cols)


def hm80_table(log_rho_min, log_rho_max, log_u_min, log_u_max, P, T, version_date=None):
    """An HM80 Table from arrays: P and T of shape (num_rho, num_u) on the grid
    ln rho_i = log_rho_min + i (log_rho_max - log_rho_min) / (num_rho - 1) and
    the same in ln u (natural logs of kg/m^3 and J/kg; Pa, K).  version_date:
    YYYYMMDD (default: today, UTC; eoskit's HM80 materials expect 20230710)."""
    w = "eoskit.hm80_table"
    P, T = _array(w, "P", P, 2), _array(w, "T", T, 2)
    if P.shape != T.shape:
        raise _error(EOS_EINVAL, "%s: P has shape %s and T %s (expected the same "
                     "(num_rho, num_u))" % (w, P.shape, T.shape))
    return Table("HM80", _date(version_date), None, log_rho_min=float(log_rho_min),
                 log_rho_max=float(log_rho_max), log_u_min=float(log_u_min),
                 log_u_max=float(log_u_max), P=P, T=T)


def _date(version_date):
    return int(time.strftime("%Y%m%d", time.gmtime())) if version_date is None \
        else int(version_date)


def _table(t, where):
    """A Table from a Table or a path."""
    if isinstance(t, Table):
        return t
    if isinstance(t, (str, bytes, os.PathLike)):
        return read_table(t)
    raise TypeError("%s: expected an eoskit.Table or a table file, got %s"
                    % (where, type(t).__name__))


def _sesame_args(t, w):
    rho, T = _array(w, "rho", t.rho, 1), _array(w, "T", t.T, 1)
    cols = [_array(w, n, getattr(t, n), 2) for n in "uPcs"]
    for n, a in zip("uPcs", cols):
        if a.shape != (rho.size, T.size):
            raise _error(EOS_EINVAL, "%s: %s has shape %s (expected (num_rho, num_T) = (%d, %d))"
                         % (w, n, a.shape, rho.size, T.size))
    return [rho.size, T.size, rho, T] + cols


def _hm80_args(t, w):
    P, T = _array(w, "P", t.P, 2), _array(w, "T", t.T, 2)
    if P.shape != T.shape:
        raise _error(EOS_EINVAL, "%s: P has shape %s and T %s (expected the same)"
                     % (w, P.shape, T.shape))
    return [P.shape[0], P.shape[1]], P, T


def _report(t, where):
    t = _table(t, where)
    name = t.path or "(arrays)"
    if t.format == "HM80":
        (nr, nu), P, T = _hm80_args(t, where)
        return _eoskit._inspect_hm80(name, nr, nu, P, T)
    return _eoskit._inspect_sesame(name, *_sesame_args(t, where))


def inspect_table(table):
    """Runs eoskit's table check (tables::inspect_sesame_table or
    inspect_hm80_table) on a Table or a table file and returns the defects
    found, a list of TableDefect (empty: none found).  The table is not
    changed."""
    kinds, _ = _report(table, "eoskit.inspect_table")
    return [TableDefect(k, d, n, of, unit, i if i >= 0 else None, j if j >= 0 else None)
            for k, d, n, of, unit, i, j in kinds if n > 0]


def table_summary(table):
    """The check's report as eoskit prints it (TableDefects::summary())."""
    return _report(table, "eoskit.table_summary")[1]


def write_table(path, table, material=None):
    """Writes a Table (read_table, sesame_table, hm80_table, or one with its
    arrays changed) to `path` in SWIFT's format: SESAME-style loads as a
    custom material (EoS:planetary_custom_N_table_file, MaterialIDs 900-909)
    or under a SESAME/ANEOS material's key, HM80 under the EoS:
    planetary_HM80_*_table_file keys.  material: the "# Material" header line
    (default: the file's name).  What eoskit's reader would refuse (axes not
    finite, negative or not increasing, sizes, version_date) raises
    eoskit.Error before anything is written; a failed write leaves no file."""
    if not isinstance(table, Table):
        raise TypeError("eoskit.write_table: expected an eoskit.Table, got %s"
                        % type(table).__name__)
    path = os.fspath(path)
    w = "eoskit.write_table"
    material = os.path.basename(path) if material is None else str(material)
    if table.format == "HM80":
        (nr, nu), P, T = _hm80_args(table, w)
        _eoskit._write_hm80(path, material, table.version_date, nr, nu,
                            float(table.log_rho_min), float(table.log_rho_max),
                            float(table.log_u_min), float(table.log_u_max), P, T)
    else:
        _eoskit._write_sesame(path, material, table.version_date, *_sesame_args(table, w))
