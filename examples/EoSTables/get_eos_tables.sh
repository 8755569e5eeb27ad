#!/usr/bin/env bash
#
# get_eos_tables.sh -- fetch and verify the tabulated planetary equations of
# state (SWIFT's HM80, SESAME-style, ANEOS, AQUA, CMS19 and CD21 tables) that
# eoskit reads.
#
# Every file is fetched to a temporary file in the destination directory, its
# SHA-256 is compared with the known-good checksums below and only then is it
# moved into place, so a table under its real name is always complete.
# Run with --help for the options.
#
# Exit status: 0 success; 1 one or more tables failed (download or copy error,
# checksum mismatch, bad format, missing); 2 usage error (bad option, unknown
# table name or material ID, unreadable IC file); 3 a required tool is missing
# (curl/wget, sha256sum/shasum, h5dump).

set -euo pipefail

PROG=${0##*/}
SCRIPT_DIR=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd -P)
readonly PROG SCRIPT_DIR

readonly DEFAULT_URL="https://virgodb.cosma.dur.ac.uk/swift-webstorage/EoS/"
readonly IC_DATASET="/PartType0/MaterialIDs"

# The tables, in SWIFT's material-ID order: "ID|file|bytes|sha256 [sha256...]".
# Where more than one revision of a file is known to be good (CMS19_H.txt,
# CMS19_He.txt), every accepted checksum is listed, the first one being the
# revision in the project's mirror.
readonly TABLES=(
  "200|HM80_HHe.txt|260832|c1ded254602de027acf56707d3cd2277f5c9012b17f8fe150ef229bad66dcd75"
  "201|HM80_ice.txt|260831|0fdb308fa95221a052c5375a42a7e8f02949505414be8f1fa0567ffd5e7ac52b"
  "202|HM80_rock.txt|260832|e85b9c87374615dd26e4f622699f23fe911691c2bd6fe8f79df7f64f1da7109c"
  "300|SESAME_iron_2140.txt|144337|e9d3b1abd8bd09f72c846cbcab786dfb99fd72930db4b60fe1dc8c4ca4dba3a1"
  "301|SESAME_basalt_7530.txt|162749|6db0e72cfdfdaf217ddf71fdb85f285cf0c0069695ec4cb2f05dd67b4af7d483"
  "302|SESAME_water_7154.txt|151260|279a7f6cf26b580fa768a61c4d5248249f924a3156c757cff4458cd9fc911af6"
  "303|SS08_water.txt|3669072|50cc709ca9453f5383089f46b96ce35c92b062fa0aecd7154981aadaf4e70911"
  "304|AQUA_H20.txt|27604242|607522b71582ad70aad37c56d9f321c4f01d475999f833414ab37c7405cf25d2"
  "305|CMS19_H.txt|2080764|dea362f552208e9848c587c3befc032868de311a01dd1d628917efadd60a452e ffdec421849fd4218af5dc4f30ac2ce54d10f89b3cf9705a49d47f986c7ff454"
  "306|CMS19_He.txt|2080787|875de0575a0be4366d2c4dc53391002598e1ac119327fe4061917aededabfd3b 3d759b563ba0c4d511370cf612d510c3c56120515f04d09427ed60e995cbc255"
  "307|CD21_HHe.txt|1784977|8dccb8145c9b9fde943c79037b58711fa178284fd4b2cd8278a3be63bef6af1e"
  "400|ANEOS_forsterite_S19.txt|39067522|81ca291e96262aea8f1006233a01764f96bac703d37533c65b27d7ed4013f1c7"
  "401|ANEOS_iron_S20.txt|41435726|168d667ae8f74465e2ac393f7aad805c069ce39e11411bb8f9caecca83272768"
  "402|ANEOS_Fe85Si15_S20.txt|41487447|db28af227d7f9f8be58dac5f55581122966a8a05ee7caee035a2a02c91cf44a4"
)

usage() {
  cat <<EOF
Usage: $PROG [options]

Fetch SWIFT's public planetary equation-of-state tables into a directory and
verify each against the known-good SHA-256 checksums built into this script.
Without options, all ${#TABLES[@]} tables are downloaded into $SCRIPT_DIR .

What to fetch (default: every table):
  --only NAME...    only these tables; each NAME is a file name (HM80_HHe.txt,
                    the .txt may be left off) or a SWIFT material ID (300);
                    names may also be separated by commas
  --for IC.hdf5     only the tables that the material IDs in the dataset
                    $IC_DATASET of this SWIFT initial-conditions
                    file need (read with h5dump, Debian package hdf5-tools);
                    may be repeated and combined with --only

Where from and to:
  --dest DIR        destination directory (default: the script's directory)
  --from DIR        copy from a local mirror DIR instead of downloading
  --url URL         download from URL/<file> (default: $DEFAULT_URL)
  --downloader PROG use PROG (curl or wget) to download (default: curl if
                    installed, else wget)

Behaviour:
  --skip-missing    a table absent from the mirror (or answered 404 by the
                    server, or absent from DIR with --check) is a warning,
                    not an error
  --allow-unknown   accept a file whose checksum is not a known-good one if
                    its format is valid (it is reported as "unknown revision");
                    without it such a file is rejected
  --check           only verify the tables already in the destination
  --list            list the tables: ID, file, size, sha256 and whether each
                    is present and verified in the destination
  -h, --help        show this help

A table already present with a known-good checksum is left alone ("up to
date"). A fetched file is written to a temporary file first and moved into
place only once verified; a file that fails is removed. A file whose checksum
is unknown has its format checked: '#' header lines (11 for HM80_*, 12 for the
SESAME-style tables), an 8-digit version_date line, the grid sizes and as many
values as they announce.

Material IDs 0, 100-104 and 190-199 use analytic equations of state and need
no table; 900-909 are user custom tables, which cannot be downloaded.

Exit status: 0 success, 1 a table failed, 2 usage error, 3 missing tool.
EOF
}

# ---------------------------------------------------------------- helpers

die() { # die STATUS MESSAGE...
  local status=$1
  shift
  printf '%s: error: %s\n' "$PROG" "$*" >&2
  exit "$status"
}

# One line per table: status word, file (material ID), details.
say() { # say STATUS FILE DETAILS
  printf '%-12s %-34s %s\n' "$1" "$2" "$3"
}

# Temporary files to remove however the script ends.
CURRENT_TMP=""
WORK_DIR=""
# shellcheck disable=SC2317  # cleanup is only called from the traps
cleanup() {
  if [ -n "$CURRENT_TMP" ]; then rm -f -- "$CURRENT_TMP"; fi
  if [ -n "$WORK_DIR" ]; then rm -rf -- "$WORK_DIR"; fi
}
trap cleanup EXIT
trap 'cleanup; trap - INT; kill -INT $$' INT
trap 'cleanup; exit 143' TERM

work_dir() { # creates WORK_DIR on first use
  if [ -z "$WORK_DIR" ]; then
    WORK_DIR=$(mktemp -d "${TMPDIR:-/tmp}/get_eos_tables.XXXXXX") ||
      die 3 "cannot create a temporary directory"
  fi
}

SHA_TOOL=""
find_sha_tool() {
  if command -v sha256sum >/dev/null 2>&1; then
    SHA_TOOL=sha256sum
  elif command -v shasum >/dev/null 2>&1; then
    SHA_TOOL=shasum
  else
    die 3 "neither sha256sum nor shasum found: apt-get install -y coreutils"
  fi
}

sha256_of() { # sha256_of FILE -> prints the hex digest
  local out
  if [ "$SHA_TOOL" = sha256sum ]; then
    out=$(sha256sum <"$1") || return 1
  else
    out=$(shasum -a 256 <"$1") || return 1
  fi
  printf '%s\n' "${out%% *}"
}

size_of() { # size_of FILE -> bytes
  local n
  n=$(wc -c <"$1") || return 1
  printf '%s\n' "${n//[[:space:]]/}"
}

# Look a table up by file name; sets E_ID, E_FILE, E_SIZE, E_SUMS.
E_ID="" E_FILE="" E_SIZE="" E_SUMS=""
lookup_file() {
  local entry rest
  for entry in "${TABLES[@]}"; do
    E_ID=${entry%%|*}
    rest=${entry#*|}
    E_FILE=${rest%%|*}
    rest=${rest#*|}
    E_SIZE=${rest%%|*}
    E_SUMS=${rest#*|}
    if [ "$E_FILE" = "$1" ]; then return 0; fi
  done
  return 1
}

lookup_id() { # lookup_id ID -> prints the file name
  local entry
  for entry in "${TABLES[@]}"; do
    if [ "${entry%%|*}" = "$1" ]; then
      entry=${entry#*|}
      printf '%s\n' "${entry%%|*}"
      return 0
    fi
  done
  return 1
}

is_known_sum() { # is_known_sum FILE SUM (after lookup_file FILE)
  local s
  for s in $E_SUMS; do
    if [ "$s" = "$2" ]; then return 0; fi
  done
  return 1
}

expected_sums_text() { # "X" or "X or Y"
  local s text=""
  for s in $E_SUMS; do
    if [ -z "$text" ]; then text=$s; else text="$text or $s"; fi
  done
  printf '%s\n' "$text"
}

# Classify a material ID with no table of its own; prints a note and returns 0,
# or returns 1 if the ID is not a SWIFT planetary material ID at all.
note_tableless_id() {
  local id=$1
  if [ "$id" -eq 0 ] || { [ "$id" -ge 100 ] && [ "$id" -le 104 ]; } ||
    { [ "$id" -ge 190 ] && [ "$id" -le 199 ]; }; then
    say "no table" "material $id" "analytic equation of state: nothing to fetch"
    return 0
  fi
  if [ "$id" -ge 900 ] && [ "$id" -le 909 ]; then
    say "no table" "material $id" "user custom table: cannot be downloaded, supply your own file"
    return 0
  fi
  return 1
}

# ----------------------------------------------------------- format check

# validate_format PATH NAME: prints a description of the table and returns 0,
# or prints the reason it is malformed and returns 1.
validate_format() {
  local path=$1 name=$2 kind headers
  case $name in
    HM80_*) kind=HM80 headers=11 ;;
    *) kind=SESAME headers=12 ;;
  esac
  awk -v H="$headers" -v kind="$kind" '
    function posint(s) { return s ~ /^[0-9]+$/ && s + 0 > 0 }
    function fail(msg) { print msg; bad = 1; exit 1 }
    { sub(/\r$/, "") }
    NR == 1 && substr($0, 1, 1) != "#" {
      fail("first line does not start with \"#\"")
    }
    NR <= H {
      if (substr($0, 1, 1) != "#")
        fail("line " NR " is not a \"#\" header line (a " kind " table has " H ")")
      next
    }
    NR == H + 1 {
      if (substr($0, 1, 1) == "#")
        fail("more than " H " \"#\" header lines (a " kind " table has " H ")")
      if ($0 !~ /^[ \t]*[0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][ \t]*$/)
        fail("line " NR " is not an 8-digit version_date: \"" substr($0, 1, 40) "\"")
      version = $1
      next
    }
    NR == H + 2 {
      if (kind == "HM80") {
        if (NF < 6 || !posint($3) || !posint($6))
          fail("line " NR " is not \"log_rho_min log_rho_max num_rho log_u_min log_u_max num_u\"")
        n1 = $3; n2 = $6; expected = 6 + 2 * n1 * n2
      } else {
        if (NF < 2 || !posint($1) || !posint($2))
          fail("line " NR " is not \"num_rho num_T\"")
        n1 = $1; n2 = $2; expected = 2 + n1 + n2 + 4 * n1 * n2
      }
      count = NF
      next
    }
    { count += NF }
    END {
      if (bad) exit 1
      if (NR == 0) { print "empty file"; exit 1 }
      if (NR <= H + 1) { print "file ends after line " NR ", inside the header"; exit 1 }
      if (count < expected) {
        printf "truncated: %d of the %d values announced by the header\n", count, expected
        exit 1
      }
      if (kind == "HM80")
        desc = sprintf("HM80 table, version_date %s, %d x %d grid", version, n1, n2)
      else
        desc = sprintf("SESAME-style table, version_date %s, %d rho x %d T", version, n1, n2)
      if (count > expected) desc = desc sprintf(", %d values past the table", count - expected)
      print desc
    }
  ' "$path"
}

# --------------------------------------------------------------- fetching

DOWNLOADER=""
find_downloader() {
  if [ -n "$DOWNLOADER" ]; then
    command -v "$DOWNLOADER" >/dev/null 2>&1 ||
      die 3 "--downloader $DOWNLOADER: not found (apt-get install -y $DOWNLOADER)"
    return 0
  fi
  if command -v curl >/dev/null 2>&1; then
    DOWNLOADER=curl
  elif command -v wget >/dev/null 2>&1; then
    DOWNLOADER=wget
  else
    die 3 "neither curl nor wget found: install one (apt-get install -y curl) or copy from a mirror with --from DIR"
  fi
}

last_line() { # last non-empty line of a file, without a trailing CR
  awk 'NF { line = $0 } END { sub(/\r$/, "", line); print line }' "$1"
}

# download URL OUT: sets FETCH_ERR to a message on failure; returns 0 on
# success, 4 if the server has no such file, 1 otherwise.
FETCH_ERR=""
download() {
  local url=$1 out=$2 errf code rc
  work_dir
  errf="$WORK_DIR/download.err"
  : >"$errf"
  if [ "$DOWNLOADER" = curl ]; then
    local progress=(-sS)
    if [ -t 2 ]; then progress=(--progress-bar); fi
    if code=$(curl -fL --retry 2 --connect-timeout 30 "${progress[@]}" \
      -w '%{http_code}' -o "$out" -- "$url" 2>"$errf"); then
      return 0
    else
      rc=$?
    fi
    if [ "$code" = 000 ]; then code=""; fi
    FETCH_ERR="curl exit $rc${code:+, HTTP status $code}: $(last_line "$errf")"
    if [ "$code" = 404 ] || [ "$code" = 410 ] || [ "$rc" = 37 ]; then return 4; fi
    return 1
  fi
  if wget -nv --tries=3 --timeout=60 -O "$out" -- "$url" 2>"$errf"; then
    return 0
  else
    rc=$?
  fi
  FETCH_ERR="wget exit $rc: $(last_line "$errf")"
  if [ "$rc" = 8 ] && grep -Eq 'ERROR (404|410)' "$errf"; then return 4; fi
  return 1
}

N_FETCHED=0 N_UPTODATE=0 N_UNKNOWN=0 N_SKIPPED=0 N_FAILED=0 N_OK=0 N_MISSING=0

# fetch_one FILE: make DEST/FILE a verified copy; a failure is reported and
# counted in N_FAILED (the return status is always 0).
fetch_one() {
  local file=$1 label target sum fmt replaced="" verb src tmp rc
  lookup_file "$file"
  label="$file ($E_ID)"
  target="$DEST/$file"

  if [ -f "$target" ]; then
    sum=$(sha256_of "$target")
    if is_known_sum "$file" "$sum"; then
      say "up to date" "$label" "sha256 ok, not fetched again"
      N_UPTODATE=$((N_UPTODATE + 1))
      return 0
    fi
    if [ "$ALLOW_UNKNOWN" = 1 ] && fmt=$(validate_format "$target" "$file"); then
      say "up to date" "$label" "unknown revision kept (--allow-unknown): sha256 $sum; format OK ($fmt)"
      N_UNKNOWN=$((N_UNKNOWN + 1))
      return 0
    fi
    replaced="; replaced a copy with unverified sha256 $sum"
  fi

  tmp=$(mktemp "$DEST/.$file.XXXXXX.part") ||
    die 1 "cannot create a temporary file in $DEST"
  CURRENT_TMP=$tmp

  if [ -n "$FROM" ]; then
    src="$FROM/$file"
    verb=copied
    if [ ! -f "$src" ]; then
      rm -f -- "$tmp"
      CURRENT_TMP=""
      if [ "$SKIP_MISSING" = 1 ]; then
        say "skipped" "$label" "not in mirror $FROM (--skip-missing)"
        N_SKIPPED=$((N_SKIPPED + 1))
        return 0
      fi
      say "FAILED" "$label" "not found in mirror $FROM (use --skip-missing to skip it)"
      N_FAILED=$((N_FAILED + 1))
      return 0
    fi
    if ! cp -- "$src" "$tmp" 2>/dev/null; then
      rm -f -- "$tmp"
      CURRENT_TMP=""
      say "FAILED" "$label" "cannot copy $src"
      N_FAILED=$((N_FAILED + 1))
      return 0
    fi
    src="from $FROM"
  else
    find_downloader
    src="${BASE_URL%/}/$file"
    verb=downloaded
    rc=0
    download "$src" "$tmp" || rc=$?
    if [ "$rc" != 0 ]; then
      rm -f -- "$tmp"
      CURRENT_TMP=""
      if [ "$rc" = 4 ] && [ "$SKIP_MISSING" = 1 ]; then
        say "skipped" "$label" "not on the server $src (--skip-missing)"
        N_SKIPPED=$((N_SKIPPED + 1))
        return 0
      fi
      say "FAILED" "$label" "download of $src failed ($FETCH_ERR)"
      N_FAILED=$((N_FAILED + 1))
      return 0
    fi
    src="from $src"
  fi

  sum=$(sha256_of "$tmp")
  if is_known_sum "$file" "$sum"; then
    if ! install_tmp "$tmp" "$target"; then
      say "FAILED" "$label" "verified, but cannot move it into place as $target"
      N_FAILED=$((N_FAILED + 1))
      return 0
    fi
    say "$verb" "$label" "sha256 ok, $(size_of "$target") bytes $src$replaced"
    N_FETCHED=$((N_FETCHED + 1))
    return 0
  fi

  if fmt=$(validate_format "$tmp" "$file"); then
    if [ "$ALLOW_UNKNOWN" = 1 ]; then
      if ! install_tmp "$tmp" "$target"; then
        say "FAILED" "$label" "cannot move it into place as $target"
        N_FAILED=$((N_FAILED + 1))
        return 0
      fi
      say "$verb" "$label" "unknown revision accepted (--allow-unknown): sha256 $sum is not a known-good one; format OK ($fmt) $src$replaced"
      N_UNKNOWN=$((N_UNKNOWN + 1))
      return 0
    fi
    rm -f -- "$tmp"
    CURRENT_TMP=""
    say "FAILED" "$label" "checksum mismatch: expected $(expected_sums_text), got $sum ($src); format OK ($fmt), so it may be an unknown revision: re-run with --allow-unknown to accept it"
  else
    rm -f -- "$tmp"
    CURRENT_TMP=""
    say "FAILED" "$label" "checksum mismatch: expected $(expected_sums_text), got $sum ($src); format check failed: $fmt"
  fi
  N_FAILED=$((N_FAILED + 1))
  return 0
}

install_tmp() { # install_tmp TMP TARGET: readable per the umask, then rename
  local mode
  mode=$(printf '%o' $((0666 & ~$(umask))))
  if chmod "$mode" "$1" && mv -f -- "$1" "$2"; then
    CURRENT_TMP=""
    return 0
  fi
  rm -f -- "$1"
  CURRENT_TMP=""
  return 1
}

# check_one FILE: verify DEST/FILE without fetching.
check_one() {
  local file=$1 label target sum fmt
  lookup_file "$file"
  label="$file ($E_ID)"
  target="$DEST/$file"
  if [ ! -f "$target" ]; then
    if [ "$SKIP_MISSING" = 1 ]; then
      say "missing" "$label" "not in $DEST (--skip-missing)"
    else
      say "MISSING" "$label" "not in $DEST"
    fi
    N_MISSING=$((N_MISSING + 1))
    return 0
  fi
  sum=$(sha256_of "$target")
  if is_known_sum "$file" "$sum"; then
    say "ok" "$label" "sha256 ok"
    N_OK=$((N_OK + 1))
    return 0
  fi
  if fmt=$(validate_format "$target" "$file"); then
    if [ "$ALLOW_UNKNOWN" = 1 ]; then
      say "unknown" "$label" "unknown revision accepted (--allow-unknown): sha256 $sum; format OK ($fmt)"
      N_UNKNOWN=$((N_UNKNOWN + 1))
      return 0
    fi
    say "FAILED" "$label" "checksum mismatch: expected $(expected_sums_text), got $sum; format OK ($fmt), so it may be an unknown revision (--allow-unknown accepts it)"
  else
    say "FAILED" "$label" "checksum mismatch: expected $(expected_sums_text), got $sum; format check failed: $fmt"
  fi
  N_FAILED=$((N_FAILED + 1))
  return 0
}

list_tables() {
  local file status sum fmt s first
  printf '%-4s %-26s %10s  %-64s  %s\n' ID FILE BYTES SHA256 "STATUS (in $DEST)"
  for file in $SELECTED; do
    lookup_file "$file"
    if [ ! -f "$DEST/$file" ]; then
      status="missing"
    else
      sum=$(sha256_of "$DEST/$file")
      if is_known_sum "$file" "$sum"; then
        status="present, verified"
      elif fmt=$(validate_format "$DEST/$file" "$file"); then
        status="present, unknown revision $sum (format OK)"
      else
        status="present, BAD: sha256 $sum, $fmt"
      fi
    fi
    first=1
    for s in $E_SUMS; do
      if [ "$first" = 1 ]; then
        printf '%-4s %-26s %10s  %-64s  %s\n' "$E_ID" "$E_FILE" "$E_SIZE" "$s" "$status"
        first=0
      else
        printf '%-4s %-26s %10s  %-64s  %s\n' "" "" "" "$s" "(also a known-good revision)"
      fi
    done
  done
  echo "Material IDs 0, 100-104, 190-199: analytic, no table; 900-909: user custom tables (not downloadable)."
}

# --------------------------------------------------------------- selection

SELECTED=""   # space-separated file names, in table order once finalised
WANTED=" "    # " file file ... " as requested, any order
EXPLICIT=0    # 1 once --only or --for selected something (possibly nothing)

want() { # want FILE
  case $WANTED in
    *" $1 "*) ;;
    *) WANTED="$WANTED$1 " ;;
  esac
}

select_token() { # select_token NAME-OR-ID (from --only)
  local tok=$1 file
  if [[ $tok =~ ^[0-9]+$ ]]; then
    tok=$((10#$tok))
    if file=$(lookup_id "$tok"); then
      want "$file"
      return 0
    fi
    note_tableless_id "$tok" ||
      die 2 "--only: $tok is not a SWIFT planetary material ID with a table (see --list)"
    return 0
  fi
  file=${tok##*/}
  if lookup_file "$file"; then
    want "$file"
  elif lookup_file "$file.txt"; then
    want "$file.txt"
  else
    die 2 "--only: unknown table '$tok' (see --list for the names and material IDs)"
  fi
}

select_for_ic() { # select_for_ic IC.hdf5
  local ic=$1 data hdr errf ids id file bad
  [ -e "$ic" ] || die 2 "--for: $ic: no such file"
  if [ ! -f "$ic" ] || [ ! -r "$ic" ]; then die 2 "--for: $ic: not a readable file"; fi
  if ! command -v h5dump >/dev/null 2>&1; then
    printf '%s: error: --for needs h5dump to read %s; install it with:\n' "$PROG" "$ic" >&2
    printf '  apt-get install -y hdf5-tools\n' >&2
    exit 3
  fi
  work_dir
  data="$WORK_DIR/ids.txt" hdr="$WORK_DIR/h5dump.out" errf="$WORK_DIR/h5dump.err"
  rm -f -- "$data"
  if ! h5dump -y -w0 -o "$data" -d "$IC_DATASET" "$ic" >"$hdr" 2>"$errf"; then
    if grep -q 'unable to open file' "$errf"; then
      die 2 "--for: $ic is not an HDF5 file h5dump can open"
    fi
    die 2 "--for: $ic has no dataset $IC_DATASET (is it a SWIFT planetary initial-conditions file?)"
  fi
  if grep -q 'H5T_IEEE_F\|H5T_STRING\|H5T_COMPOUND' "$hdr"; then
    die 2 "--for: $ic: $IC_DATASET is not an integer dataset"
  fi
  [ -f "$data" ] || die 2 "--for: h5dump wrote no data for $IC_DATASET in $ic"
  # Values are comma/space separated; drop any "(i,j):" index prefixes.
  ids=$(sed 's/([0-9, ]*)://g' "$data" | tr -s ', \t\r' '\n' | awk 'NF' | sort -un)
  [ -n "$ids" ] || die 2 "--for: $ic: $IC_DATASET is empty"
  bad=""
  for id in $ids; do
    [[ $id =~ ^-?[0-9]+$ ]] || die 2 "--for: $ic: $IC_DATASET holds a non-integer value '$id'"
  done
  say "IC file" "$ic" "material IDs: $(printf '%s\n' "$ids" | paste -s -d ' ' -)"
  for id in $ids; do
    if file=$(lookup_id "$id"); then
      want "$file"
    elif ! note_tableless_id "$id"; then
      bad="$bad $id"
    fi
  done
  [ -z "$bad" ] || die 2 "--for: $ic uses material IDs that are not SWIFT planetary IDs:$bad"
}

finalise_selection() {
  local entry rest file
  SELECTED=""
  for entry in "${TABLES[@]}"; do
    rest=${entry#*|}
    file=${rest%%|*}
    if [ "$EXPLICIT" = 0 ]; then
      SELECTED="$SELECTED $file"
    else
      case $WANTED in *" $file "*) SELECTED="$SELECTED $file" ;; esac
    fi
  done
  SELECTED=${SELECTED# }
}

# ----------------------------------------------------------------- options

DEST=$SCRIPT_DIR
FROM=""
BASE_URL=$DEFAULT_URL
MODE=fetch
SKIP_MISSING=0
ALLOW_UNKNOWN=0
ONLY_TOKENS=()
IC_FILES=()

need_arg() { # need_arg OPTION NARGS-LEFT
  [ "$2" -ge 2 ] || die 2 "$1 needs an argument (see --help)"
}

while [ $# -gt 0 ]; do
  case $1 in
    --dest | --from | --url | --for | --downloader)
      need_arg "$1" $#
      case $1 in
        --dest) DEST=$2 ;;
        --from) FROM=$2 ;;
        --url) BASE_URL=$2 ;;
        --for) IC_FILES+=("$2") ;;
        --downloader) DOWNLOADER=$2 ;;
      esac
      shift 2
      ;;
    --dest=*) DEST=${1#*=}; shift ;;
    --from=*) FROM=${1#*=}; shift ;;
    --url=*) BASE_URL=${1#*=}; shift ;;
    --for=*) IC_FILES+=("${1#*=}"); shift ;;
    --downloader=*) DOWNLOADER=${1#*=}; shift ;;
    --only | --only=*)
      if [ "$1" != --only ]; then
        ONLY_TOKENS+=("${1#*=}")
      elif [ $# -lt 2 ] || [[ $2 == -* ]]; then
        die 2 "--only needs at least one table name or material ID"
      fi
      shift
      while [ $# -gt 0 ] && [[ $1 != -* ]]; do
        ONLY_TOKENS+=("$1")
        shift
      done
      ;;
    --skip-missing) SKIP_MISSING=1; shift ;;
    --allow-unknown) ALLOW_UNKNOWN=1; shift ;;
    --check | --list)
      if [ "$MODE" != fetch ] && [ "$MODE" != "${1#--}" ]; then
        die 2 "--check and --list cannot be combined"
      fi
      MODE=${1#--}
      shift
      ;;
    -h | --help) usage; exit 0 ;;
    --) shift; [ $# -eq 0 ] || die 2 "unexpected argument '$1' (table names go after --only)" ;;
    -*) die 2 "unknown option '$1' (see --help)" ;;
    *) die 2 "unexpected argument '$1' (table names go after --only)" ;;
  esac
done

case $DOWNLOADER in
  "" | curl | wget) ;;
  *) die 2 "--downloader must be curl or wget, not '$DOWNLOADER'" ;;
esac
[ -n "$DEST" ] || die 2 "--dest needs a directory"
if [ -n "$FROM" ]; then
  [ -d "$FROM" ] || die 2 "--from: mirror directory $FROM does not exist"
  FROM=$(cd -- "$FROM" && pwd -P)
fi

find_sha_tool

tok=""
for tok in ${ONLY_TOKENS[@]+"${ONLY_TOKENS[@]}"}; do
  EXPLICIT=1
  IFS=, read -r -a parts <<<"$tok"
  for part in ${parts[@]+"${parts[@]}"}; do
    [ -n "$part" ] && select_token "$part"
  done
done
for ic in ${IC_FILES[@]+"${IC_FILES[@]}"}; do
  EXPLICIT=1
  select_for_ic "$ic"
done
finalise_selection

# ------------------------------------------------------------------- main

if [ "$MODE" != fetch ] && [ -d "$DEST" ]; then DEST=$(cd -- "$DEST" && pwd -P); fi

case $MODE in
  list)
    list_tables
    exit 0
    ;;
  check)
    for file in $SELECTED; do check_one "$file"; done
    missing_fail=0
    if [ "$SKIP_MISSING" = 0 ]; then missing_fail=$N_MISSING; fi
    echo "Summary: $N_OK ok, $N_UNKNOWN unknown revision accepted, $N_MISSING missing, $N_FAILED failed in $DEST"
    if [ $((N_FAILED + missing_fail)) -gt 0 ]; then exit 1; fi
    exit 0
    ;;
esac

if [ -z "$SELECTED" ]; then
  echo "Summary: nothing to fetch (no selected material needs a table)"
  exit 0
fi
mkdir -p -- "$DEST" 2>/dev/null || die 1 "cannot create the destination directory $DEST"
[ -w "$DEST" ] || die 1 "destination directory $DEST is not writable (choose another with --dest DIR)"
DEST=$(cd -- "$DEST" && pwd -P)

for file in $SELECTED; do
  fetch_one "$file"
done
echo "Summary: $N_FETCHED fetched, $N_UPTODATE up to date, $N_UNKNOWN unknown revision accepted, $N_SKIPPED skipped, $N_FAILED failed in $DEST"
if [ "$N_FAILED" -gt 0 ]; then exit 1; fi
exit 0
