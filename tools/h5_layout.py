#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""The layout of a SWIFT-style HDF5 snapshot, one line per group, dataset and
attribute (name, type, shape; no values), sorted, so that two codes' snapshots
of one scene can be compared with diff (doc/hdf5_io.md):

    tools/h5_layout.py SWIFT_SNAPSHOT > swift.txt
    tools/h5_layout.py EOSKIT_SNAPSHOT > eoskit.txt
    diff swift.txt eoskit.txt

Sizes that follow the particle or cell count are written N and C; storage
(chunks, filters) is shown with --storage.  Needs h5py and numpy."""
import sys

import h5py
import numpy as np


def kind(dtype):
    if dtype.kind in "SaU" or h5py.check_string_dtype(dtype) is not None:
        return "string"
    return dtype.name


def main(argv):
    storage = "--storage" in argv
    paths = [a for a in argv if not a.startswith("--")]
    if len(paths) != 1:
        sys.exit(__doc__)
    lines = []
    with h5py.File(paths[0], "r") as f:
        n = int(f["Header"].attrs["NumPart_ThisFile"][0]) if "Header" in f else -1
        c = int(f["Cells/Meta-data"].attrs["nr_cells"][0]) if "Cells/Meta-data" in f else -1

        def shape(s):
            return "(" + ", ".join("N" if d == n else "C" if d == c else str(d) for d in s) + ")"

        def attrs(path, obj):
            for name, value in obj.attrs.items():
                v = np.asarray(value)
                lines.append("%s @%s: %s %s" % (path, name, kind(v.dtype), shape(v.shape)))

        def visit(name, obj):
            path = "/" + name
            link = f.get(name, getlink=True)
            if isinstance(link, h5py.SoftLink):
                lines.append("%s -> %s" % (path, link.path))
                return
            if isinstance(obj, h5py.Dataset):
                extra = ""
                if storage:
                    extra = " chunks=%s filters=%s" % (obj.chunks, obj.compression or "none")
                lines.append("%s: %s %s%s" % (path, kind(obj.dtype), shape(obj.shape), extra))
            else:
                lines.append(path + "/")
            attrs(path, obj)

        attrs("/", f)
        f.visititems(visit)
        # visititems does not follow soft links: list them too.
        for name in f:
            link = f.get(name, getlink=True)
            if isinstance(link, h5py.SoftLink):
                lines.append("/%s -> %s" % (name, link.path))
    print("\n".join(sorted(set(lines))))


if __name__ == "__main__":
    main(sys.argv[1:])
