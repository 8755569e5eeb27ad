#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
#
# Test of examples/EoSTables/get_eos_tables.sh against the local table folder.
#
# Environment:
#   EOSKIT_TABLE_MIRROR    the table folder; without it tests/tables.sh looks
#                          at ../shared/eos_tables beside the source tree, then
#                          at examples/EoSTables (tables a user fetched)
#   EOSKIT_REQUIRE_TABLES  1: no table folder is a failure, not a skip (CI)
#   EOSKIT_GET_EOS_TABLES  the script under test (default: found from $srcdir
#                          or from this file's directory)
#   srcdir                 set by Automake's test harness: this file's directory
#   top_builddir           set by Automake: a planetary build there is also
#                          installed (eoskit-get-tables) and tried
#
# Exit status (Automake's conventions): 0 all sub-tests passed, 1 a sub-test
# failed, 77 skipped (no tables), 99 hard error (script under test not found).
# Prints one "PASS: ...", "FAIL: ..." or "SKIP: ..." line per sub-test and a
# closing count of passed, failed and skipped sub-tests.

# The sub-test functions are called through subtest(), not by name:
# shellcheck disable=SC2317
if [ -z "${BASH_VERSION:-}" ]; then exec bash "$0" "$@"; fi
set -u
export LC_ALL=C

here=$(cd -- "$(dirname -- "$0")" && pwd -P)

# ------------------------------------------------------------- locate things

script=""
for cand in "${EOSKIT_GET_EOS_TABLES:-}" \
  "${srcdir:+$srcdir/../examples/EoSTables/get_eos_tables.sh}" \
  "$here/../examples/EoSTables/get_eos_tables.sh"; do
  if [ -n "$cand" ] && [ -f "$cand" ]; then
    script=$cand
    break
  fi
done
if [ -z "$script" ]; then
  echo "ERROR: cannot find examples/EoSTables/get_eos_tables.sh (set EOSKIT_GET_EOS_TABLES)"
  exit 99
fi
script="$(cd -- "$(dirname -- "$script")" && pwd -P)/$(basename -- "$script")"
top=$(cd -- "$(dirname -- "$script")/../.." && pwd -P)

# shellcheck disable=SC1091  # tests/tables.sh, checked on its own
. "$here/tables.sh"
# The ten tables of the project's mirror (the four others are ~40 MB each).
MIRRORED=(CD21_HHe.txt CMS19_H.txt CMS19_He.txt HM80_HHe.txt HM80_ice.txt HM80_rock.txt
  SESAME_basalt_7530.txt SESAME_iron_2140.txt SESAME_water_7154.txt SS08_water.txt)
UNMIRRORED=(AQUA_H20.txt ANEOS_forsterite_S19.txt ANEOS_iron_S20.txt ANEOS_Fe85Si15_S20.txt)
N_TABLES=$(awk '$3 == "table"' "$(dirname -- "$script")/materials.list" | wc -l)
source_dir=$(eoskit_table_dir "$top")
missing=$(eoskit_missing_tables "$source_dir" "${MIRRORED[@]}")
if [ -n "$missing" ]; then
  if eoskit_tables_required; then
    echo "FAIL: the table folder: $missing (EOSKIT_REQUIRE_TABLES=1)"
    exit 1
  fi
  echo "SKIP: every sub-test: $missing"
  exit 77
fi
source_dir=$(cd -- "$source_dir" && pwd -P)
# Known-good checksums of the mirrored tables: the folder's SHA256SUMS when it
# has one (the project's mirror), else those of the files themselves.
source_sum() { # source_sum FILE
  if [ -f "$source_dir/SHA256SUMS" ]; then
    awk -v f="$1" '$2 == f {print $1}' "$source_dir/SHA256SUMS"
  else
    sha256sum <"$source_dir/$1" | awk '{print $1}'
  fi
}
# Known-good checksums that are not in the mirror's SHA256SUMS (from its README).
OTHER_SUMS=(
  607522b71582ad70aad37c56d9f321c4f01d475999f833414ab37c7405cf25d2
  81ca291e96262aea8f1006233a01764f96bac703d37533c65b27d7ed4013f1c7
  168d667ae8f74465e2ac393f7aad805c069ce39e11411bb8f9caecca83272768
  db28af227d7f9f8be58dac5f55581122966a8a05ee7caee035a2a02c91cf44a4
  ffdec421849fd4218af5dc4f30ac2ce54d10f89b3cf9705a49d47f986c7ff454
  3d759b563ba0c4d511370cf612d510c3c56120515f04d09427ed60e995cbc255
)

T=$(mktemp -d "${TMPDIR:-/tmp}/test_get_eos_tables.XXXXXX") || exit 99
# The sub-tests copy from a folder of links to exactly the ten tables, so that
# they do not depend on what else the table folder holds.
mirror="$T/mirror"
mkdir -p "$mirror"
for f in "${MIRRORED[@]}"; do
  ln -s "$source_dir/$f" "$mirror/$f"
  printf '%s  %s\n' "$(source_sum "$f")" "$f"
done >"$mirror/SHA256SUMS"
SERVER_PID=""
cleanup() {
  if [ -n "$SERVER_PID" ]; then
    kill "$SERVER_PID" 2>/dev/null
    wait "$SERVER_PID" 2>/dev/null
  fi
  rm -rf -- "$T"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# ------------------------------------------------------------------ helpers

OUT="$T/out"
RC=0
WHY=""
NPASS=0 NFAIL=0 NSKIP=0

# The script runs without EOSKIT_TABLE_MIRROR (its default for --from), except
# where a sub-test sets it.
run() { # run ARGS...: the script's output goes to $OUT, its status to RC
  env -u EOSKIT_TABLE_MIRROR "$BASH" "$script" "$@" >"$OUT" 2>&1
  RC=$?
}

run_path() { # run_path PATH ARGS...: run with a restricted PATH
  local p=$1
  shift
  env -u EOSKIT_TABLE_MIRROR PATH="$p" "$BASH" "$script" "$@" >"$OUT" 2>&1
  RC=$?
}

subtest() { # subtest DESCRIPTION FUNCTION
  local desc=$1
  WHY=""
  : >"$OUT"
  if "$2"; then
    echo "PASS: $desc"
    NPASS=$((NPASS + 1))
  elif [ "$WHY" = SKIP ]; then
    NSKIP=$((NSKIP + 1))
  else
    echo "FAIL: $desc${WHY:+ -- $WHY}"
    sed -e 's/^/    | /' "$OUT" | head -n 40
    NFAIL=$((NFAIL + 1))
  fi
}

skip() { # skip MESSAGE: call as "skip ...; return 1"
  echo "SKIP: $*"
  WHY=SKIP
}

why() { WHY=$*; return 1; }

expect_rc() { [ "$RC" = "$1" ] || why "exit status $RC, expected $1"; }

expect_out() { # expect_out EXTENDED-REGEX
  grep -Eq -- "$1" "$OUT" || why "output lacks /$1/"
}

expect_no_out() {
  if grep -Eq -- "$1" "$OUT"; then why "output has /$1/"; fi
}

count_out() { grep -Ec -- "$1" "$OUT"; }

expect_count() { # expect_count N REGEX
  local n
  n=$(count_out "$2")
  [ "$n" = "$1" ] || why "$n output lines match /$2/, expected $1"
}

# expect_files DIR FILE...: DIR holds exactly these files (nothing else, so
# no temporary .part files either); no FILE means DIR is empty or absent.
expect_files() {
  local dir=$1 have want
  shift
  have=$(if [ -d "$dir" ]; then ls -A "$dir"; fi | sort | paste -s -d ' ' -)
  want=$(if [ $# -gt 0 ]; then printf '%s\n' "$@"; fi | sort | paste -s -d ' ' -)
  [ "$have" = "$want" ] || why "$dir holds [$have], expected [$want]"
}

sha() { sha256sum <"$1" | awk '{print $1}'; }

mirror_sum() { awk -v f="$1" '$2 == f {print $1}' "$mirror/SHA256SUMS"; }

# new_mirror NAME: a temporary mirror of symbolic links to the real one.
new_mirror() {
  local m="$T/$1" f
  mkdir -p "$m"
  for f in "${MIRRORED[@]}"; do ln -sf "$mirror/$f" "$m/$f"; done
  printf '%s\n' "$m"
}

# own_copy MIRROR FILE: replace the link by a writable copy.
own_copy() {
  rm -f -- "$1/$2"
  cp -- "$mirror/$2" "$1/$2"
  chmod u+w "$1/$2"
}

flip_byte() { # flip_byte FILE OFFSET: xor one bit of one byte
  local b
  b=$(od -An -tu1 -j "$2" -N1 "$1" | tr -d ' \n')
  # shellcheck disable=SC2059  # the format is the octal escape of the byte
  printf "\\$(printf '%03o' $((b ^ 1)))" |
    dd of="$1" bs=1 seek="$2" conv=notrunc 2>/dev/null
}

# restricted_bin DIR NAME...: a PATH directory with links to every command on
# PATH except NAME...
restricted_bin() {
  local bin=$1 d f n x skip_it
  shift
  mkdir -p "$bin"
  local IFS=:
  for d in $PATH; do
    [ -d "$d" ] || continue
    for f in "$d"/*; do
      n=${f##*/}
      skip_it=0
      for x in "$@"; do
        if [ "$n" = "$x" ]; then skip_it=1; fi
      done
      if [ "$skip_it" = 0 ] && [ -x "$f" ] && [ ! -e "$bin/$n" ]; then
        ln -s "$f" "$bin/$n"
      fi
    done
  done
}

# ---------------------------------------------------------------- sub-tests

t_help() {
  local opt
  run --help
  expect_rc 0 || return 1
  for opt in --dest --from --url --only --for --list --check --skip-missing --allow-unknown; do
    expect_out "$opt" || return 1
  done
}

t_bad_usage() {
  run --no-such-option
  expect_rc 2 || return 1
  expect_out "unknown option" || return 1
  run --only
  expect_rc 2 || return 1
  run --dest
  expect_rc 2 || return 1
  run --from "$T/no-such-mirror" --dest "$T/d_bad"
  expect_rc 2 || return 1
  expect_out "no-such-mirror" || return 1
  expect_files "$T/d_bad"
}

# The registry's checksums (materials.list) against the mirror's own
# SHA256SUMS and README, when the table folder is the project's mirror.
t_mirror_sane() {
  local f s list
  list="$(dirname -- "$script")/materials.list"
  [ -f "$source_dir/SHA256SUMS" ] || { skip "registry checksums against the mirror's SHA256SUMS: $source_dir has none"; return 1; }
  for f in "${MIRRORED[@]}"; do
    s=$(source_sum "$f")
    [ -n "$s" ] || why "$source_dir/SHA256SUMS has no $f" || return 1
    awk -v f="$f" -v s="$s" '$5 == f { for (i = 7; i <= NF; ++i) if ($i == s) ok = 1 } END { exit !ok }' \
      "$list" || why "materials.list lacks $f's sha256 $s" || return 1
  done
  for s in "${OTHER_SUMS[@]}"; do
    grep -q " $s" "$list" || why "materials.list lacks the known-good sha256 $s" || return 1
  done
}

DFULL="$T/d_full"
t_full_copy() {
  local f
  run --from "$mirror" --dest "$DFULL" --skip-missing
  expect_rc 0 || return 1
  expect_files "$DFULL" "${MIRRORED[@]}" || return 1
  (cd "$DFULL" && sha256sum -c --quiet "$mirror/SHA256SUMS") >/dev/null 2>&1 ||
    why "sha256sum -c of the mirror's SHA256SUMS fails in $DFULL" || return 1
  expect_count 10 '^copied ' || return 1
  expect_count 4 '^skipped ' || return 1
  for f in "${UNMIRRORED[@]}"; do
    expect_out "^skipped +$f .*not in mirror" || return 1
  done
  expect_out '^Summary: 10 fetched, 0 up to date, 0 unknown revision accepted, 4 skipped, 0 failed' || return 1
}

t_idempotent() {
  local before after
  [ -d "$DFULL" ] || why "no destination from the previous sub-test" || return 1
  before=$(ls -li --full-time "$DFULL")
  run --from "$mirror" --dest "$DFULL" --skip-missing
  expect_rc 0 || return 1
  expect_count 10 '^up to date ' || return 1
  expect_no_out '^copied ' || return 1
  expect_out '^Summary: 0 fetched, 10 up to date' || return 1
  after=$(ls -li --full-time "$DFULL")
  [ "$before" = "$after" ] || why "files in $DFULL were rewritten" || return 1
  # Up-to-date files need no source at all: an empty mirror will do.
  mkdir -p "$T/empty_mirror"
  run --from "$T/empty_mirror" --dest "$DFULL" --only "${MIRRORED[@]}"
  expect_rc 0 || return 1
  expect_count 10 '^up to date '
}

t_missing_in_mirror() {
  local m d="$T/d_missing"
  run --from "$mirror" --dest "$d" --only AQUA_H20.txt
  expect_rc 1 || return 1
  expect_out "AQUA_H20.txt.*not found in mirror $mirror" || return 1
  expect_files "$d" || return 1
  m=$(new_mirror m_missing)
  rm -f "$m/HM80_ice.txt"
  run --from "$m" --dest "$d" --only HM80_ice.txt 300
  expect_rc 1 || return 1
  expect_out "^FAILED +HM80_ice.txt \(201\) +not found in mirror $m" || return 1
  expect_out "^copied +SESAME_iron_2140.txt" || return 1
  expect_files "$d" SESAME_iron_2140.txt || return 1
  run --from "$m" --dest "$d" --only HM80_ice.txt 300 --skip-missing
  expect_rc 0 || return 1
  expect_out "^skipped +HM80_ice.txt" || return 1
  expect_out "^up to date +SESAME_iron_2140.txt"
}

t_only_name() {
  local d="$T/d_only_name"
  run --from "$mirror" --dest "$d" --only HM80_ice.txt SS08_water
  expect_rc 0 || return 1
  expect_files "$d" HM80_ice.txt SS08_water.txt || return 1
  expect_count 2 '^copied ' || return 1
  # The mirror as CI sees it, relative to the repository top.
  if [ -d "$top/../shared/eos_tables" ]; then
    (cd "$top" && run --from ../shared/eos_tables --dest "$d" --only=CD21_HHe.txt)
    expect_files "$d" HM80_ice.txt SS08_water.txt CD21_HHe.txt
  fi
}

t_default_dest() {
  local dir="$T/script_copy"
  mkdir -p "$dir"
  cp -- "$script" "$(dirname -- "$script")/materials.list" "$dir/"
  (cd "$T" && env -u EOSKIT_TABLE_MIRROR "$BASH" "$dir/get_eos_tables.sh" --from "$mirror" \
    --only 300) >"$OUT" 2>&1
  RC=$?
  expect_rc 0 || return 1
  expect_files "$dir" get_eos_tables.sh materials.list SESAME_iron_2140.txt
}

t_only_id() {
  local d="$T/d_only_id"
  run --from "$mirror" --dest "$d" --only 300 HM80_HHe.txt
  expect_rc 0 || return 1
  expect_files "$d" SESAME_iron_2140.txt HM80_HHe.txt || return 1
  run --from "$mirror" --dest "$d" --only 305,306 --skip-missing
  expect_rc 0 || return 1
  expect_files "$d" SESAME_iron_2140.txt HM80_HHe.txt CMS19_H.txt CMS19_He.txt
}

t_only_tableless() {
  local d="$T/d_tableless"
  run --from "$mirror" --dest "$d" --only 0 101 195 905
  expect_rc 0 || return 1
  expect_count 4 '^no table ' || return 1
  expect_out 'material 905 .*custom' || return 1
  expect_files "$d" || return 1
  run --from "$mirror" --dest "$d" --only 555
  expect_rc 2 || return 1
  expect_out 555 || return 1
  run --from "$mirror" --dest "$d" --only No_such_table.txt
  expect_rc 2 || return 1
  expect_out No_such_table || return 1
  expect_files "$d"
}

t_corrupt() {
  local m d="$T/d_corrupt" f=SESAME_iron_2140.txt size bad
  m=$(new_mirror m_corrupt)
  own_copy "$m" "$f"
  size=$(wc -c <"$m/$f")
  flip_byte "$m/$f" $((size * 2 / 3))
  bad=$(sha "$m/$f")
  [ "$bad" != "$(mirror_sum "$f")" ] || why "the byte flip did not change the file" || return 1
  run --from "$m" --dest "$d" --only "$f"
  expect_rc 1 || return 1
  expect_out "^FAILED +$f \(300\) +checksum mismatch: expected $(mirror_sum "$f"), got $bad" || return 1
  expect_out '^Summary: 0 fetched.* 1 failed' || return 1
  expect_files "$d" || return 1
  # A flipped first byte: the checksum fails and so does the format check,
  # so not even --allow-unknown takes it.
  own_copy "$m" "$f"
  flip_byte "$m/$f" 0
  run --from "$m" --dest "$d" --only "$f" --allow-unknown
  expect_rc 1 || return 1
  expect_out "^FAILED +$f .*format check failed: first line does not start with \"#\"" || return 1
  expect_files "$d"
}

t_unknown_revision() {
  local m d="$T/d_unknown" f=CMS19_He.txt new
  m=$(new_mirror m_unknown)
  rm -f "$m/$f"
  sed '1s/$/ (a later revision)/' "$mirror/$f" >"$m/$f"
  new=$(sha "$m/$f")
  # Without --allow-unknown: reported, format-checked, rejected.
  run --from "$m" --dest "$d" --only 306
  expect_rc 1 || return 1
  expect_out "^FAILED +$f \(306\) +checksum mismatch: expected $(mirror_sum "$f") or 3d759b56[0-9a-f]+, got $new" || return 1
  expect_out "format OK \(SESAME-style table, version_date 20220905, 281 rho x 121 T\).*unknown revision.*--allow-unknown" || return 1
  expect_files "$d" || return 1
  # With --allow-unknown: accepted and reported as such.
  run --from "$m" --dest "$d" --only 306 --allow-unknown
  expect_rc 0 || return 1
  expect_out "^copied +$f \(306\) +unknown revision accepted \(--allow-unknown\): sha256 $new" || return 1
  expect_out '1 unknown revision accepted' || return 1
  expect_files "$d" "$f" || return 1
  [ "$(sha "$d/$f")" = "$new" ] || why "installed file is not the unknown revision" || return 1
  # Kept on a second run; --check flags it unless --allow-unknown.
  run --from "$m" --dest "$d" --only 306 --allow-unknown
  expect_rc 0 || return 1
  expect_out "^up to date +$f .*unknown revision kept" || return 1
  run --check --dest "$d" --only 306
  expect_rc 1 || return 1
  expect_out "^FAILED +$f .*checksum mismatch.*format OK" || return 1
  run --check --dest "$d" --only 306 --allow-unknown
  expect_rc 0 || return 1
  expect_out "^unknown +$f .*unknown revision accepted" || return 1
  # Without --allow-unknown, a fetch replaces it with a known-good copy.
  run --from "$mirror" --dest "$d" --only 306
  expect_rc 0 || return 1
  expect_out "^copied +$f .*replaced a copy with unverified sha256 $new" || return 1
  [ "$(sha "$d/$f")" = "$(mirror_sum "$f")" ] || why "not replaced by the known-good copy"
}

t_bad_format() {
  local m d="$T/d_badfmt" size
  m=$(new_mirror m_badfmt)
  rm -f "$m/HM80_HHe.txt" "$m/SESAME_water_7154.txt" "$m/SESAME_basalt_7530.txt" \
    "$m/SS08_water.txt" "$m/CD21_HHe.txt" "$m/HM80_rock.txt"
  sed '2d' "$mirror/HM80_HHe.txt" >"$m/HM80_HHe.txt"                 # 10 header lines
  sed '1a\
# an extra comment line' "$mirror/SESAME_water_7154.txt" >"$m/SESAME_water_7154.txt" # 13
  sed '13s/^20220714/2022071/' "$mirror/SESAME_basalt_7530.txt" >"$m/SESAME_basalt_7530.txt"
  size=$(wc -c <"$mirror/SS08_water.txt")
  head -c $((size / 2)) "$mirror/SS08_water.txt" >"$m/SS08_water.txt" # truncated
  : >"$m/CD21_HHe.txt"                                                 # empty
  sed '13s/100 /0 /' "$mirror/HM80_rock.txt" >"$m/HM80_rock.txt"      # num_rho = 0
  run --from "$m" --dest "$d" --allow-unknown --only HM80_HHe.txt SESAME_water_7154.txt \
    SESAME_basalt_7530.txt SS08_water.txt CD21_HHe.txt HM80_rock.txt
  expect_rc 1 || return 1
  expect_count 6 '^FAILED .*checksum mismatch: expected [0-9a-f]{64}, got [0-9a-f]{64}.*format check failed' || return 1
  expect_out '^FAILED +HM80_HHe.txt .*line 11 is not a "#" header line \(a HM80 table has 11\)' || return 1
  expect_out '^FAILED +SESAME_water_7154.txt .*more than 12 "#" header lines' || return 1
  expect_out '^FAILED +SESAME_basalt_7530.txt .*line 13 is not an 8-digit version_date' || return 1
  expect_out '^FAILED +SS08_water.txt .*truncated: [0-9]+ of the 240295 values' || return 1
  expect_out '^FAILED +CD21_HHe.txt .*format check failed: empty file' || return 1
  expect_out '^FAILED +HM80_rock.txt .*line 13 is not "log_rho_min' || return 1
  expect_files "$d"
}

t_check() {
  local d="$T/d_check" f=HM80_rock.txt before
  [ -d "$DFULL" ] || why "no destination from the full-copy sub-test" || return 1
  run --check --dest "$DFULL"
  expect_rc 1 || return 1
  expect_count 4 '^MISSING ' || return 1
  run --check --dest "$DFULL" --skip-missing
  expect_rc 0 || return 1
  expect_count 10 '^ok ' || return 1
  expect_out '^Summary: 10 ok, 0 unknown revision accepted, 4 missing, 0 failed' || return 1
  cp -r "$DFULL" "$d"
  flip_byte "$d/$f" 5000
  before=$(sha "$d/$f")
  run --check --dest "$d" --skip-missing
  expect_rc 1 || return 1
  expect_out "^FAILED +$f \(202\) +checksum mismatch: expected $(mirror_sum "$f"), got $before" || return 1
  expect_count 9 '^ok ' || return 1
  [ "$(sha "$d/$f")" = "$before" ] || why "--check modified $f" || return 1
  expect_files "$d" "${MIRRORED[@]}"
}

t_list() {
  local f s
  [ -d "$DFULL" ] || why "no destination from the full-copy sub-test" || return 1
  run --list --dest "$DFULL"
  expect_rc 0 || return 1
  expect_count 14 '^[0-9]{3} ' || return 1
  for f in "${MIRRORED[@]}"; do
    expect_out "^[0-9]{3} +$f +[0-9]+ +$(mirror_sum "$f") +present, verified" || return 1
  done
  for f in "${UNMIRRORED[@]}"; do
    expect_out "^[0-9]{3} +$f +[0-9]+ +[0-9a-f]{64} +missing" || return 1
  done
  for s in "${OTHER_SUMS[@]}"; do
    expect_out "$s" || return 1
  done
  expect_out '^304 +AQUA_H20.txt +27604242 ' || return 1
  expect_out '^300 +SESAME_iron_2140.txt +144337 '
}

# Write an HDF5 file with /PartType0/<dataset> = the given integers.
make_hdf5() { # make_hdf5 FILE DATASET INT...
  local file=$1 dset=$2 py
  shift 2
  for py in python3 /usr/bin/python3; do
    if command -v "$py" >/dev/null 2>&1 &&
      "$py" -c 'import h5py, numpy' >/dev/null 2>&1; then
      "$py" - "$file" "$dset" "$@" <<'EOF'
import sys
import h5py
import numpy
path, dset, values = sys.argv[1], sys.argv[2], [int(v) for v in sys.argv[3:]]
with h5py.File(path, "w") as f:
    f.create_dataset("/PartType0/" + dset, data=numpy.array(values, dtype=numpy.int32))
    f.create_dataset("/PartType0/Masses", data=numpy.ones(len(values)))
EOF
      return $?
    fi
  done
  if command -v h5import >/dev/null 2>&1; then
    printf '%s\n' "$@" >"$T/h5import.txt"
    cat >"$T/h5import.cfg" <<EOF
PATH /PartType0/$dset
INPUT-CLASS TEXTIN
INPUT-SIZE 32
RANK 1
DIMENSION-SIZES $#
OUTPUT-CLASS IN
OUTPUT-SIZE 32
OUTPUT-ARCHITECTURE STD
OUTPUT-BYTE-ORDER LE
EOF
    h5import "$T/h5import.txt" -c "$T/h5import.cfg" -o "$file" >/dev/null 2>&1
    return $?
  fi
  return 1
}

t_for_ic() {
  local d="$T/d_for" ic="$T/ic.hdf5" noid="$T/ic_no_ids.hdf5"
  if ! command -v h5dump >/dev/null 2>&1; then
    skip "--for sub-test: h5dump not installed (apt-get install -y hdf5-tools)"
    return 1
  fi
  if ! make_hdf5 "$ic" MaterialIDs 101 300 300 200 ||
    ! make_hdf5 "$noid" ParticleIDs 1 2 3 4; then
    skip "--for sub-test: cannot write HDF5 (no python3-h5py, no h5import)"
    return 1
  fi
  run --for "$ic" --from "$mirror" --dest "$d"
  expect_rc 0 || return 1
  expect_files "$d" SESAME_iron_2140.txt HM80_HHe.txt || return 1
  expect_out '^IC file .*material IDs: 101 200 300$' || return 1
  expect_out '^no table +material 101 ' || return 1
  expect_count 2 '^copied ' || return 1
  run --for "$ic" --check --dest "$d"
  expect_rc 0 || return 1
  expect_count 2 '^ok ' || return 1
  run --for "$noid" --from "$mirror" --dest "$T/d_for_noid"
  expect_rc 2 || return 1
  expect_out "ic_no_ids.hdf5 has no dataset /PartType0/MaterialIDs" || return 1
  expect_files "$T/d_for_noid" || return 1
  run --for "$T/no_such_ic.hdf5" --from "$mirror" --dest "$T/d_for_noid"
  expect_rc 2 || return 1
  expect_out "no_such_ic.hdf5: no such file"
}

NOTOOLS="$T/bin_notools"
t_no_h5dump() {
  restricted_bin "$NOTOOLS" curl wget h5dump
  : >"$T/fake.hdf5"
  run_path "$NOTOOLS" --for "$T/fake.hdf5" --from "$mirror" --dest "$T/d_noh5"
  expect_rc 3 || return 1
  expect_out '^  apt-get install -y hdf5-tools$' || return 1
  expect_files "$T/d_noh5"
}

t_no_downloader() {
  [ -d "$NOTOOLS" ] || restricted_bin "$NOTOOLS" curl wget h5dump
  run_path "$NOTOOLS" --dest "$T/d_nodl" --only 300
  expect_rc 3 || return 1
  expect_out 'neither curl nor wget found' || return 1
  expect_files "$T/d_nodl" || return 1
  # Nothing to download: no downloader needed.
  run_path "$NOTOOLS" --dest "$DFULL" --only 300
  expect_rc 0 || return 1
  expect_out '^up to date +SESAME_iron_2140.txt'
}

# A web server on the loopback interface serving $T/www, for the download
# path; it stops by itself after 5 minutes.
start_server() {
  local i
  command -v python3 >/dev/null 2>&1 || return 1
  cat >"$T/server.py" <<'EOF'
import functools, http.server, os, sys, threading
root, portfile = sys.argv[1], sys.argv[2]
class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass
handler = functools.partial(Quiet, directory=root)
server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
with open(portfile + ".tmp", "w") as f:
    f.write(str(server.server_address[1]))
os.rename(portfile + ".tmp", portfile)
threading.Timer(300, server.shutdown).start()
server.serve_forever()
EOF
  python3 "$T/server.py" "$T/www" "$T/port" >"$T/server.log" 2>&1 &
  SERVER_PID=$!
  for i in $(seq 1 100); do
    if [ -s "$T/port" ]; then
      PORT=$(cat "$T/port")
      return 0
    fi
    kill -0 "$SERVER_PID" 2>/dev/null || return 1
    sleep 0.1
    : "$i"
  done
  return 1
}

PORT=""
t_download() {
  local d="$T/d_dl" m tool f=SESAME_iron_2140.txt
  mkdir -p "$T/www"
  ln -s "$mirror" "$T/www/good"
  m=$(new_mirror www/bad)
  own_copy "$m" "$f"
  flip_byte "$m/$f" 3000
  if ! start_server; then
    skip "download sub-test: cannot start a loopback web server (python3)"
    return 1
  fi
  for tool in curl wget; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      echo "SKIP: download with $tool: not installed"
      continue
    fi
    rm -rf "$d"
    run --downloader "$tool" --url "http://127.0.0.1:$PORT/good/" --dest "$d" --only 300 202
    expect_rc 0 || return 1
    expect_count 2 "^downloaded .*sha256 ok, [0-9]+ bytes from http://127.0.0.1:$PORT/good/" || return 1
    expect_files "$d" SESAME_iron_2140.txt HM80_rock.txt || return 1
    run --downloader "$tool" --url "http://127.0.0.1:$PORT/good/" --dest "$d" --only 300
    expect_out '^up to date +SESAME_iron_2140.txt' || return 1
    # 404: an error, or a skip with --skip-missing; no file either way.
    run --downloader "$tool" --url "http://127.0.0.1:$PORT/good/" --dest "$d" --only 304
    expect_rc 1 || return 1
    expect_out "^FAILED +AQUA_H20.txt \(304\) +download of http://127.0.0.1:$PORT/good/AQUA_H20.txt failed" || return 1
    run --downloader "$tool" --url "http://127.0.0.1:$PORT/good/" --dest "$d" --only 304 --skip-missing
    expect_rc 0 || return 1
    expect_out '^skipped +AQUA_H20.txt' || return 1
    expect_files "$d" SESAME_iron_2140.txt HM80_rock.txt || return 1
    # A corrupted download is rejected and removed.
    rm -rf "$d"
    run --downloader "$tool" --url "http://127.0.0.1:$PORT/bad/" --dest "$d" --only 300
    expect_rc 1 || return 1
    expect_out "^FAILED +$f .*checksum mismatch: expected $(mirror_sum "$f"), got $(sha "$m/$f")" || return 1
    expect_files "$d" || return 1
  done
}

# No network: the first download that cannot reach the server stops the
# script at once, with the way to do without (--from, EOSKIT_TABLE_MIRROR).
t_offline() {
  local tool port start took
  port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()') ||
    why "cannot pick a free port" || return 1
  for tool in curl wget; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      echo "SKIP: offline with $tool: not installed"
      continue
    fi
    start=$(date +%s)
    run --downloader "$tool" --url "http://127.0.0.1:$port/" --dest "$T/d_offline"
    took=$(($(date +%s) - start))
    expect_rc 1 || return 1
    expect_count 1 '^FAILED ' || return 1
    expect_out "cannot reach the table server \(http://127.0.0.1:$port/\)" || return 1
    expect_out "stopped here; $((N_TABLES - 1)) other table\(s\) not tried" || return 1
    expect_out '--from DIR' || return 1
    expect_out 'EOSKIT_TABLE_MIRROR=DIR' || return 1
    [ "$took" -le 10 ] || why "$tool: took $took s to give up" || return 1
    expect_files "$T/d_offline" || return 1
  done
}

# EOSKIT_TABLE_MIRROR is the default for --from (but not when --url is given).
t_env_mirror() {
  local d="$T/d_env"
  EOSKIT_TABLE_MIRROR=$mirror "$BASH" "$script" --dest "$d" --only 300 >"$OUT" 2>&1
  RC=$?
  expect_rc 0 || return 1
  expect_out "^copied +SESAME_iron_2140.txt \(300\) +sha256 ok, 144337 bytes from $mirror" || return 1
  expect_files "$d" SESAME_iron_2140.txt || return 1
  EOSKIT_TABLE_MIRROR="$T/no_such_dir" "$BASH" "$script" --dest "$d" --only 300 >"$OUT" 2>&1
  RC=$?
  expect_rc 2 || return 1
  expect_out "EOSKIT_TABLE_MIRROR=$T/no_such_dir: no such directory" || return 1
  EOSKIT_TABLE_MIRROR="$T/no_such_dir" "$BASH" "$script" --dest "$T/d_env2" --only 300 \
    --url "http://127.0.0.1:1/" >"$OUT" 2>&1
  RC=$?
  expect_rc 1 || return 1
  expect_out "download of http://127.0.0.1:1/SESAME_iron_2140.txt failed"
}

# The table list is the registry's (materials.list): a newly registered
# table is fetched by ID, file name or symbol, and listed, with no other change.
t_registry_list() {
  local dir="$T/registry_copy" d="$T/d_registry" m sum
  mkdir -p "$dir"
  cp -- "$script" "$dir/get_eos_tables.sh"
  m=$(new_mirror m_registry)
  cp -- "$mirror/SESAME_water_7154.txt" "$m/NEW_water.txt"
  sum=$(sha "$m/NEW_water.txt")
  { cat "$(dirname -- "$script")/materials.list"
    echo "308 NEW_water table SESAME NEW_water.txt $(wc -c <"$m/NEW_water.txt") $sum"
  } >"$dir/materials.list"
  for name in 308 NEW_water.txt NEW_water; do
    rm -rf "$d"
    env -u EOSKIT_TABLE_MIRROR "$BASH" "$dir/get_eos_tables.sh" --from "$m" --dest "$d" \
      --only "$name" >"$OUT" 2>&1
    RC=$?
    expect_rc 0 || return 1
    expect_out "^copied +NEW_water.txt \(308\) +sha256 ok" || return 1
    expect_files "$d" NEW_water.txt || return 1
  done
  env -u EOSKIT_TABLE_MIRROR "$BASH" "$dir/get_eos_tables.sh" --list --dest "$d" >"$OUT" 2>&1
  RC=$?
  expect_rc 0 || return 1
  expect_out "^308 +NEW_water.txt +[0-9]+ +$sum +present, verified" || return 1
  # A broken list is a clear error naming the file and line.
  echo "309 broken" >>"$dir/materials.list"
  env -u EOSKIT_TABLE_MIRROR "$BASH" "$dir/get_eos_tables.sh" --list >"$OUT" 2>&1
  RC=$?
  expect_rc 3 || return 1
  expect_out "materials.list:[0-9]+: not \"ID symbol kind family file bytes sha256...\": 309 broken" || return 1
  rm -f "$dir/materials.list"
  env -u EOSKIT_TABLE_MIRROR "$BASH" "$dir/get_eos_tables.sh" --list >"$OUT" 2>&1
  RC=$?
  expect_rc 3 || return 1
  expect_out "cannot read the material list $dir/materials.list"
}

# make install puts the script in bindir as eoskit-get-tables, with the
# registry's list in pkgdatadir; installed, it needs nothing from the source
# tree and fetches into the current directory.
t_installed() {
  local prefix="$T/prefix" cwd="$T/cwd" installed
  mkdir -p "$cwd"
  ${MAKE:-make} -s -C "${top_builddir:?}/examples" install prefix="$prefix" >"$OUT" 2>&1 ||
    why "make install failed" || return 1
  installed="$prefix/bin/eoskit-get-tables"
  [ -x "$installed" ] || why "no executable $installed" || return 1
  [ -f "$prefix/share/eoskit/materials.list" ] || why "no $prefix/share/eoskit/materials.list" || return 1
  if grep -qF "$top" "$installed"; then why "the installed script names the source tree $top"; return 1; fi
  (cd "$cwd" && env -u EOSKIT_TABLE_MIRROR "$installed" --help) >"$OUT" 2>&1
  expect_out '^Usage: eoskit-get-tables ' || return 1
  expect_out "registry \($prefix/share/eoskit/materials.list\)" || return 1
  (cd "$cwd" && env -u EOSKIT_TABLE_MIRROR "$installed" --from "$mirror" --only 300) >"$OUT" 2>&1
  RC=$?
  expect_rc 0 || return 1
  expect_files "$cwd" SESAME_iron_2140.txt || return 1
  ${MAKE:-make} -s -C "$top_builddir/examples" uninstall prefix="$prefix" >"$OUT" 2>&1 ||
    why "make uninstall failed" || return 1
  if [ -e "$installed" ] || [ -e "$prefix/share/eoskit/materials.list" ]; then
    why "make uninstall left the script or its list"
  fi
}

t_shellcheck() {
  if ! command -v shellcheck >/dev/null 2>&1; then
    skip "shellcheck: not installed (apt-get install -y shellcheck)"
    return 1
  fi
  shellcheck "$script" "$here/$(basename -- "$0")" "$here/tables.sh" "$here/case_driver.sh" \
    >"$OUT" 2>&1 ||
    why "shellcheck reports problems"
}

# -------------------------------------------------------------------- run

echo "# script: $script"
echo "# mirror: $mirror"
subtest "the registry's checksums are the mirror's (SHA256SUMS, README)" t_mirror_sane
subtest "--help names every option" t_help
subtest "bad usage exits 2 and fetches nothing" t_bad_usage
subtest "--from copies the 10 mirrored tables, skips the 4 others (--skip-missing)" t_full_copy
subtest "second run: 10 up to date, nothing copied or rewritten" t_idempotent
subtest "a table missing from the mirror is an error naming file and mirror" t_missing_in_mirror
subtest "--only by file name (and --from ../shared/eos_tables from the top)" t_only_name
subtest "default destination is the script's own directory" t_default_dest
subtest "--only by material ID (and name, and comma list)" t_only_id
subtest "--only with table-less IDs (0 101 195 905) and unknown ones" t_only_tableless
subtest "corrupted mirror copy: checksum mismatch reported, no file left" t_corrupt
subtest "unknown revision: format-checked, accepted only with --allow-unknown" t_unknown_revision
subtest "unknown files with a broken format are rejected" t_bad_format
subtest "--check verifies without fetching" t_check
subtest "--list shows ID, file, size, sha256 and status" t_list
subtest "--for IC.hdf5 with MaterialIDs [101 300 300 200] fetches exactly 2 tables" t_for_ic
subtest "--for without h5dump prints the apt-get line" t_no_h5dump
subtest "no curl and no wget: clear error" t_no_downloader
subtest "download (curl and wget) from a loopback web server" t_download
subtest "no network: stops at the first failure, says how to use --from" t_offline
subtest "EOSKIT_TABLE_MIRROR is the default --from" t_env_mirror
subtest "the table list is the registry's: a new table 308 by ID, file and symbol" t_registry_list
if [ "${EOSKIT_EOS:-}" = planetary ] && [ -f "${top_builddir:-}/examples/Makefile" ]; then
  subtest "make install: eoskit-get-tables with the installed registry list" t_installed
else
  echo "N/A: make install of eoskit-get-tables: planetary builds only"
fi
subtest "shellcheck is clean" t_shellcheck

# Not the "N passed, N failed" form: only check.sh prints that line.
echo "test_get_eos_tables: sub-tests passed $NPASS, failed $NFAIL, skipped $NSKIP"
if [ "$NFAIL" -gt 0 ]; then exit 1; fi
exit 0
