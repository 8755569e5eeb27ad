# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit's SWIFT adapter (doc/swift.md): the header SWIFT's planetary
# equation_of_state.h includes once eoskit-swift-setup has run, and that
# command.  Installed as $(includedir)/eoskit/swift/equation_of_state.h.
swiftincludedir = $(pkgincludedir)/swift
dist_swiftinclude_HEADERS = equation_of_state.h
dist_bin_SCRIPTS = eoskit-swift-setup
