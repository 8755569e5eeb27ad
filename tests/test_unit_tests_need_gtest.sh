#!/bin/sh
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: stands in for the unit tests when configure did not find
# GoogleTest, so that make check reports them as skipped (exit 77).
echo "SKIP: the unit tests need GoogleTest, which configure did not find (apt-get install libgtest-dev, then configure again)"
exit 77
