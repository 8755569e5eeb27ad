#!/usr/bin/python3
# SPDX-License-Identifier: LGPL-3.0-or-later
"""Sod 3D check: L1(rho) of a snapshot against the exact solution (0.5 < x < 1.5)
and the convergence slope over a resolution ladder run here.
Usage: check.py [--snapshot sodShock_0001.hdf5] [--ladder 16,24,32] [--max-l1 X]
                [--min-slope P] [--eoskit PATH] [--threads N]"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import sod_check  # noqa: E402

sys.exit(sod_check.main(dim=3, default_nt=12))
