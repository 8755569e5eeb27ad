/* eoskit's tests: the stand-in for SWIFT's planetary equation-of-state
 * header in a fake SWIFT tree.  eoskit-swift-setup replaces this file by its
 * shim (tests accept its SHA-256 with --known-sha256); built unshimmed, the
 * fake SWIFT stops here. */
#ifndef SWIFT_PLANETARY_EQUATION_OF_STATE_H
#define SWIFT_PLANETARY_EQUATION_OF_STATE_H
#error "fake SWIFT tree: run eoskit-swift-setup on it first"
#endif
