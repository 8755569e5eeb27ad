# SPDX-License-Identifier: LGPL-3.0-or-later
# Shared by bench/impact/compare_swift.sh and bench/examples/compare_swift.sh:
# what the two read from a SWIFT run and an eoskit sph run (sourced, not run).

# Seconds since $1 (a `date +%s.%N` stamp), to 0.1 s.
elapsed_since() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }
# SWIFT's timesteps file in DIR: one line per step; column 8 (Time-bins fills
# two) is the particles updated in that step.
swift_steps() { awk '!/^#/ && NF > 8 { s++ } END { print s + 0 }' "$1"/timesteps*.txt; }
swift_updates() { awk '!/^#/ && NF > 8 { u += $8 } END { printf "%.0f", u }' "$1"/timesteps*.txt; }
# The step count of an eoskit sph summary in LOG.
eoskit_steps() { awk -F: '/^  steps/ { split($2, a, " "); print a[1] }' "$1"; }
