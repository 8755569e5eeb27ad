# SPDX-License-Identifier: LGPL-3.0-or-later
# Sourced by the examples' run.sh: finds the eoskit program and Python.
#   EOSKIT  the eoskit program (default: eoskit on PATH, else ../../build/planetary/src/eoskit
#           (the top run.sh's build), else ../../build/default/src/eoskit)
#   PYTHON  the interpreter with Debian's numpy, h5py, matplotlib (default /usr/bin/python3)
examples_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ -z "${EOSKIT:-}" ]; then
  if command -v eoskit >/dev/null 2>&1; then EOSKIT=$(command -v eoskit)
  elif [ -x "$examples_dir/../build/planetary/src/eoskit" ]; then  # the top run.sh's build
    EOSKIT="$examples_dir/../build/planetary/src/eoskit"
  elif [ -x "$examples_dir/../build/default/src/eoskit" ]; then
    EOSKIT="$examples_dir/../build/default/src/eoskit"
  else
    echo "run.sh: no eoskit program: set EOSKIT=/path/to/eoskit" >&2; exit 1
  fi
fi
PYTHON=${PYTHON:-/usr/bin/python3}
export EOSKIT PYTHON
if ! "$PYTHON" -c 'import numpy, h5py, matplotlib' 2>/dev/null; then
  echo "run.sh: $PYTHON lacks numpy/h5py/matplotlib:" \
       "apt-get install -y python3-numpy python3-h5py python3-matplotlib" >&2
  exit 1
fi
# The build's configuration, from `eoskit info` (first lines).
eoskit_info=$("$EOSKIT" info 2>/dev/null | sed -n 1,20p)  # sed reads it all: no SIGPIPE under pipefail
build_eos=$(printf '%s\n' "$eoskit_info" | sed -n 's/^Equation of state: \([^ ]*\).*/\1/p')
build_gamma=$(printf '%s\n' "$eoskit_info" | sed -n 's/^Adiabatic index gamma: //p')
build_dim=$(printf '%s\n' "$eoskit_info" | sed -n 's/^Hydro dimension: //p')
# require_build EOS... DIM: stops with a message unless the build matches.
require_build() { # e.g. require_build "ideal-gas planetary" 3 5/3
  local eos_list=$1 dim=$2 gamma=${3:-}
  case " $eos_list " in *" $build_eos "*) ;; *)
    echo "run.sh: needs an eoskit built with --with-equation-of-state=${eos_list// /|} (this one: $build_eos)" >&2; exit 1 ;;
  esac
  if [ "$build_dim" != "$dim" ]; then
    echo "run.sh: needs --with-hydro-dimension=$dim (this eoskit: $build_dim)" >&2; exit 1
  fi
  if [ -n "$gamma" ] && [ "$build_gamma" != "$gamma" ]; then
    echo "run.sh: needs --with-adiabatic-index=$gamma (this eoskit: $build_gamma)" >&2; exit 1
  fi
}
# The EoS table folder: EOSKIT_TABLES, else EOSKIT_TABLE_MIRROR, else examples/EoSTables
# (fill it with examples/EoSTables/get_eos_tables.sh).
TABLES=${EOSKIT_TABLES:-${EOSKIT_TABLE_MIRROR:-$examples_dir/EoSTables}}
