#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
#
# get_eos_tables.sh -- fetch and verify the tabulated planetary equations of
# state (SWIFT's HM80, SESAME-style, ANEOS, AQUA, CMS19 and CD21 tables) that
# eoskit reads.
#
# The tables and their known-good checksums come from eoskit's material
# registry, through materials.list beside this script (installed as
# eoskit-get-tables: in the installed data folder).  Every file is fetched to
# a temporary file in the destination directory, its SHA-256 is compared with
# the known-good checksums and only then is it moved into place, so a table
# under its real name is always complete.  Run with --help for the options.
#
# Exit status: 0 success; 1 one or more tables failed (download or copy error,
# checksum mismatch, bad format, missing, server unreachable); 2 usage error
# (bad option, unknown table name or material ID, unreadable IC file); 3 a
# required tool or the material list is missing (curl/wget, sha256sum/shasum,
# h5dump).

set -euo pipefail

PROG=${0##*/}
SCRIPT_DIR=$(cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd -P)
readonly PROG SCRIPT_DIR

readonly DEFAULT_URL="https://virgodb.cosma.dur.ac.uk/swift-webstorage/EoS/"
readonly IC_DATASET="/PartType0/MaterialIDs"

# The material registry (src/equation_of_state/planetary/materials.def) as
# written by `eoskit materials --list`: one line per material, "ID symbol kind
# family file bytes sha256 [sha256...]" ('-' for none).  Where more than one
# revision of a file is known to be good (CMS19_H.txt, CMS19_He.txt), every
# accepted checksum is listed.  `make install` (eoskit-get-tables) sets these
# two lines to the installed list and to the current directory.
MATERIALS_LIST="$SCRIPT_DIR/materials.list"
DEFAULT_DEST="$SCRIPT_DIR"

M_ID=() M_SYM=() M_KIND=() M_FAM=() M_FILE=() M_SIZE=() M_SUMS=()
TABLES=() # indices into M_* of the materials with a published table
load_registry() {
  local line n=0 id sym kind fam file size sums
  [ -r "$MATERIALS_LIST" ] ||
    die 3 "cannot read the material list $MATERIALS_LIST (it comes with this script; reinstall eoskit or run the script from its source folder)"
  while IFS= read -r line || [ -n "$line" ]; do
    n=$((n + 1))
    case $line in '#'* | '') continue ;; esac
    read -r id sym kind fam file size sums <<<"$line"
    if ! [[ $id =~ ^[0-9]+$ ]] || [ -z "$sums" ] ||
      { [ "$kind" != preset ] && [ "$kind" != custom ] && [ "$kind" != table ]; }; then
      die 3 "$MATERIALS_LIST:$n: not \"ID symbol kind family file bytes sha256...\": $line"
    fi
    M_ID+=("$id") M_SYM+=("$sym") M_KIND+=("$kind") M_FAM+=("$fam")
    M_FILE+=("${file#-}") M_SIZE+=("${size#-}") M_SUMS+=("${sums#-}")
    if [ "$kind" = table ] && [ "$file" != - ]; then TABLES+=($((${#M_ID[@]} - 1))); fi
  done <"$MATERIALS_LIST"
  [ "${#TABLES[@]}" -gt 0 ] || die 3 "$MATERIALS_LIST lists no table"
}

# "0, 100-104, 190-199": the registry's IDs of one kind (and of one family,
# or of any family but one: !FAMILY).
id_ranges() { # id_ranges KIND [FAMILY|!FAMILY]
  local i id out="" first="" last=""
  for i in "${!M_ID[@]}"; do
    [ "${M_KIND[i]}" = "$1" ] || continue
    case ${2:-} in
      '') ;;
      '!'*) [ "${M_FAM[i]}" != "${2#!}" ] || continue ;;
      *) [ "${M_FAM[i]}" = "$2" ] || continue ;;
    esac
    id=${M_ID[i]}
    if [ -n "$last" ] && [ "$id" -eq $((last + 1)) ]; then
      last=$id
      continue
    fi
    if [ -n "$first" ]; then out="$out${out:+, }$(range_text "$first" "$last")"; fi
    first=$id last=$id
  done
  if [ -n "$first" ]; then out="$out${out:+, }$(range_text "$first" "$last")"; fi
  printf '%s\n' "$out"
}
range_text() { if [ "$1" = "$2" ]; then printf '%s' "$1"; else printf '%s-%s' "$1" "$2"; fi; }

# What an ID without a table is, for --help, --list and --only.
tableless_text() {
  printf 'Material IDs %s (analytic, parameters built in) and %s (custom Tillotson: your own parameter file) need no table; %s are your own custom tables, which cannot be downloaded.\n' \
    "$(id_ranges preset)" "$(id_ranges custom Til)" "$(id_ranges custom '!Til')" | fold -s -w 78 | sed "s/ *$//"
}

usage() {
  cat <<EOF
Usage: $PROG [options]

Fetch SWIFT's public planetary equation-of-state tables into a directory and
verify each against the known-good SHA-256 checksums of eoskit's material
registry ($MATERIALS_LIST).
Without options, all ${#TABLES[@]} tables are downloaded into $DEFAULT_DEST .

What to fetch (default: every table):
  --only NAME...    only these tables; each NAME is a SWIFT material ID (300),
                    a file name (SESAME_iron_2140.txt, the .txt may be left
                    off) or a registry symbol (SESAME_iron); names may also
                    be separated by commas
  --for IC.hdf5     only the tables that the material IDs in the dataset
                    $IC_DATASET of this SWIFT initial-conditions
                    file need (read with h5dump, Debian package hdf5-tools);
                    may be repeated and combined with --only

Where from and to:
  --dest DIR        destination directory (default: $DEFAULT_DEST)
  --from DIR        copy from a local folder DIR that holds the tables (a
                    mirror, or a copy fetched on another machine) instead of
                    downloading; default: \$EOSKIT_TABLE_MIRROR when it is set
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
is unknown has its format checked: '#' header lines (11 for HM80, 12 for the
SESAME-style tables), an 8-digit version_date line, the grid sizes and as many
values as they announce. Without a network the first failed connection stops
the script, which then says how to copy the tables with --from.

$(tableless_text)

Exit status: 0 success, 1 a table failed, 2 usage error, 3 missing tool or
material list.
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

# Look a table up by file name; sets E_ID, E_FILE, E_FAM, E_SIZE, E_SUMS.
E_ID="" E_FILE="" E_FAM="" E_SIZE="" E_SUMS=""
set_entry() { # set_entry INDEX
  E_ID=${M_ID[$1]} E_FILE=${M_FILE[$1]} E_FAM=${M_FAM[$1]} E_SIZE=${M_SIZE[$1]}
  E_SUMS=${M_SUMS[$1]}
}
lookup_file() {
  local i
  for i in "${TABLES[@]}"; do
    if [ "${M_FILE[i]}" = "$1" ]; then
      set_entry "$i"
      return 0
    fi
  done
  return 1
}

lookup_id() { # lookup_id ID-OR-SYMBOL -> prints the file name of its table
  local i
  for i in "${TABLES[@]}"; do
    if [ "${M_ID[i]}" = "$1" ] || [ "${M_SYM[i]}" = "$1" ]; then
      printf '%s\n' "${M_FILE[i]}"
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

expected_sums_text() { # "X", "X or Y", or a note that none is known
  local s text=""
  for s in $E_SUMS; do
    if [ -z "$text" ]; then text=$s; else text="$text or $s"; fi
  done
  printf '%s\n' "${text:-(no checksum in the registry)}"
}

# Classify a material ID with no table of its own; prints a note and returns 0,
# or returns 1 if the ID is not in the registry at all.
note_tableless_id() {
  local i
  for i in "${!M_ID[@]}"; do
    [ "${M_ID[i]}" = "$1" ] || continue
    case ${M_KIND[i]}:${M_FAM[i]} in
      preset:*) say "no table" "material $1" "analytic equation of state: nothing to fetch" ;;
      custom:Til) say "no table" "material $1" "custom Tillotson: your own parameter file, nothing to fetch" ;;
      custom:*) say "no table" "material $1" "user custom table: cannot be downloaded, supply your own file" ;;
      *) say "no table" "material $1" "no published file in the registry" ;;
    esac
    return 0
  done
  return 1
}

# ----------------------------------------------------------- format check

# validate_format PATH: prints a description of the table and returns 0,
# or prints the reason it is malformed and returns 1.
validate_format() { # (after lookup_file NAME: its family decides the format)
  local path=$1 kind headers
  case $E_FAM in
    HM80) kind=HM80 headers=11 ;;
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
# success, 4 if the server has no such file, 5 if the server cannot be
# reached at all (no network, name not resolved, connection refused or timed
# out, TLS failure), 1 otherwise.
FETCH_ERR=""
download() {
  local url=$1 out=$2 errf code rc
  work_dir
  errf="$WORK_DIR/download.err"
  : >"$errf"
  if [ "$DOWNLOADER" = curl ]; then
    local progress=(-sS)
    if [ -t 2 ]; then progress=(--progress-bar); fi
    if code=$(curl -fL --retry 2 --connect-timeout 20 "${progress[@]}" \
      -w '%{http_code}' -o "$out" -- "$url" 2>"$errf"); then
      return 0
    else
      rc=$?
    fi
    if [ "$code" = 000 ]; then code=""; fi
    FETCH_ERR="curl exit $rc${code:+, HTTP status $code}: $(last_line "$errf")"
    if [ "$code" = 404 ] || [ "$code" = 410 ] || [ "$rc" = 37 ]; then return 4; fi
    # curl: 5/6 proxy or host not resolved, 7 no connection, 28 timeout,
    # 35 TLS handshake, 60 certificate.
    case $rc in 5 | 6 | 7 | 28 | 35 | 60) return 5 ;; esac
    return 1
  fi
  if wget -nv --tries=3 --timeout=60 -O "$out" -- "$url" 2>"$errf"; then
    return 0
  else
    rc=$?
  fi
  FETCH_ERR="wget exit $rc: $(last_line "$errf")"
  if [ "$rc" = 8 ] && grep -Eq 'ERROR (404|410)' "$errf"; then return 4; fi
  # wget: 4 network failure (also a name that does not resolve), 5 TLS.
  case $rc in 4 | 5) return 5 ;; esac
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
    if [ "$ALLOW_UNKNOWN" = 1 ] && fmt=$(validate_format "$target"); then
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
      if [ "$rc" = 5 ]; then offline_stop "$src"; fi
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

  if fmt=$(validate_format "$tmp"); then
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

# offline_stop URL: the server cannot be reached, so every other download
# would fail the same way: stop now and say how to do without a network.
offline_stop() {
  local left=$((N_SELECTED - N_FETCHED - N_UPTODATE - N_UNKNOWN - N_SKIPPED - N_FAILED))
  cat >&2 <<EOF
$PROG: error: cannot reach the table server (${1%/*}/): $FETCH_ERR
$PROG: stopped here; $left other table(s) not tried. Without a network, copy the
tables from a folder that holds them (a mirror, or a copy fetched on a machine
with a network), checking each against the registry's checksums:
  $PROG --from DIR                    # DIR holds the .txt tables
  $PROG --from DIR --skip-missing     # DIR holds only some of them
  EOSKIT_TABLE_MIRROR=DIR $PROG       # the same: --from defaults to it
or give another server with --url URL.
EOF
  echo "Summary: $N_FETCHED fetched, $N_UPTODATE up to date, $N_UNKNOWN unknown revision accepted, $N_SKIPPED skipped, $N_FAILED failed, $left not tried in $DEST"
  exit 1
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
  if fmt=$(validate_format "$target"); then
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
      elif fmt=$(validate_format "$DEST/$file"); then
        status="present, unknown revision $sum (format OK)"
      else
        status="present, BAD: sha256 $sum, $fmt"
      fi
    fi
    first=1
    for s in ${E_SUMS:--}; do
      if [ "$first" = 1 ]; then
        printf '%-4s %-26s %10s  %-64s  %s\n' "$E_ID" "$E_FILE" "${E_SIZE:--}" "$s" "$status"
        first=0
      else
        printf '%-4s %-26s %10s  %-64s  %s\n' "" "" "" "$s" "(also a known-good revision)"
      fi
    done
  done
  tableless_text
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
      die 2 "--only: $tok is not a material ID of the registry (see --list)"
    return 0
  fi
  file=${tok##*/}
  if lookup_file "$file"; then
    want "$file"
  elif lookup_file "$file.txt"; then
    want "$file.txt"
  elif file=$(lookup_id "$file"); then
    want "$file"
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
  [ -z "$bad" ] || die 2 "--for: $ic uses material IDs that are not in the registry:$bad"
}

finalise_selection() {
  local i file
  SELECTED=""
  for i in "${TABLES[@]}"; do
    file=${M_FILE[i]}
    if [ "$EXPLICIT" = 0 ]; then
      SELECTED="$SELECTED $file"
    else
      case $WANTED in *" $file "*) SELECTED="$SELECTED $file" ;; esac
    fi
  done
  SELECTED=${SELECTED# }
}

# ----------------------------------------------------------------- options

load_registry
DEST=$DEFAULT_DEST
FROM=""
BASE_URL=$DEFAULT_URL
URL_GIVEN=0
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
        --url) BASE_URL=$2 URL_GIVEN=1 ;;
        --for) IC_FILES+=("$2") ;;
        --downloader) DOWNLOADER=$2 ;;
      esac
      shift 2
      ;;
    --dest=*) DEST=${1#*=}; shift ;;
    --from=*) FROM=${1#*=}; shift ;;
    --url=*) BASE_URL=${1#*=} URL_GIVEN=1; shift ;;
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
# --from defaults to $EOSKIT_TABLE_MIRROR, unless a server was chosen.
if [ -z "$FROM" ] && [ "$URL_GIVEN" = 0 ] && [ -n "${EOSKIT_TABLE_MIRROR:-}" ]; then
  FROM=$EOSKIT_TABLE_MIRROR
  [ -d "$FROM" ] || die 2 "EOSKIT_TABLE_MIRROR=$FROM: no such directory (unset it to download)"
fi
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

N_SELECTED=$(wc -w <<<"$SELECTED")
for file in $SELECTED; do
  fetch_one "$file"
done
echo "Summary: $N_FETCHED fetched, $N_UPTODATE up to date, $N_UNKNOWN unknown revision accepted, $N_SKIPPED skipped, $N_FAILED failed in $DEST"
if [ "$N_FAILED" -gt 0 ]; then exit 1; fi
exit 0
