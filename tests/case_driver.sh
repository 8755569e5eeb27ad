#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# eoskit: the Automake test driver of make check.  Like Automake's
# test-driver, but it records one result per case, not per program, so that
# a case skipped inside a test program shows in the "# SKIP:" count (and in
# check.sh's "N passed, N failed, N skipped" line) instead of passing with it.
#   --format gtest  a GoogleTest program: each "[ OK ]", "[ FAILED ]" or
#                   "[ SKIPPED ]" case line is one PASS, FAIL or SKIP (the
#                   skip reason is the message GTEST_SKIP printed); a case
#                   that started but never ended (a crash) is an ERROR.
#   --format lines  a test script printing "PASS: what", "FAIL: what" or
#                   "SKIP: what (why)" lines, one per case, or "XFAIL: what"
#                   for a known failure that the test still runs and reports
#                   (it turns into a failure, XPASS, once it passes);
#                   "N/A: what" lines, for checks that do not apply to this
#                   build, are shown but not counted.  A script that prints
#                   none gives one result from its exit status, as with
#                   Automake's test-driver.
# An exit status that contradicts the cases (non-zero with no failed case,
# or a crash) adds an ERROR result.  Exit status 77 with no case is a SKIP,
# 99 is an ERROR.
set -u

name="" log="" trs="" color=no format=lines expect_failure=no
while [ $# -gt 0 ]; do
  case $1 in
    --test-name) name=$2; shift 2 ;;
    --log-file) log=$2; shift 2 ;;
    --trs-file) trs=$2; shift 2 ;;
    --color-tests) color=$2; shift 2 ;;
    --expect-failure) expect_failure=$2; shift 2 ;;
    --enable-hard-errors) shift 2 ;;
    --format) format=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "case_driver.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
if [ -z "$name" ] || [ -z "$log" ] || [ -z "$trs" ] || [ $# -eq 0 ]; then
  echo "usage: case_driver.sh --test-name NAME --log-file LOG --trs-file TRS [--format gtest|lines] -- PROGRAM [ARGS]" >&2
  exit 2
fi
case $format in gtest | lines) ;; *) echo "case_driver.sh: --format gtest or lines" >&2; exit 2 ;; esac

trap 'rm -f "$log" "$trs"; exit 130' INT
trap 'rm -f "$log" "$trs"; exit 143' TERM

: >"$log"
GTEST_COLOR=no "$@" >>"$log" 2>&1
status=$?

# One "RESULT<TAB>case<TAB>reason" line per case.
cases=$(awk -v format="$format" '
  function flush_reason() { r = reason; reason = ""; capture = 0; return r }
  format == "gtest" {
    if ($0 ~ /^\[ RUN      \] /) { running = substr($0, 14); reason = ""; capture = 0; next }
    if ($0 ~ /: Skipped$/) { capture = 1; next }
    if (capture && reason == "" && $0 !~ /^\[/) { reason = $0; next }
    if (match($0, /^\[ +(OK|FAILED|SKIPPED) +\] [^ ]+.* \([0-9]+ ms\)$/)) {
      word = $2 == "OK" ? "PASS" : $2 == "FAILED" ? "FAIL" : "SKIP"
      what = $0; sub(/^\[[^]]*\] /, "", what); sub(/ \([0-9]+ ms\)$/, "", what)
      printf "%s\t%s\t%s\n", word, what, flush_reason()
      running = ""
    }
    next
  }
  /^(PASS|FAIL|SKIP|XFAIL|XPASS): / {
    word = substr($0, 1, index($0, ":") - 1); what = substr($0, length(word) + 3)
    printf "%s\t%s\t\n", word, what
  }
  END { if (format == "gtest" && running != "") printf "ERROR\t%s\tstarted but did not finish\n", running }
' "$log")

one() { printf '%s\t%s\t%s' "$1" "$name" "$2"; } # one RESULT REASON
n_fail=$(printf '%s\n' "$cases" | grep -cE $'^(FAIL|ERROR)\t')
if [ -z "$cases" ]; then
  case $status:$expect_failure in
    0:yes) cases=$(one XPASS "") ;;
    0:*) cases=$(one PASS "") ;;
    77:*) cases=$(one SKIP "$(awk 'NF { l = $0 } END { print l }' "$log")") ;;
    99:*) cases=$(one ERROR "exit status 99") ;;
    *:yes) cases=$(one XFAIL "") ;;
    *) cases=$(one FAIL "exit status $status") ;;
  esac
elif [ "$status" != 0 ] && [ "$status" != 77 ] && [ "$n_fail" = 0 ]; then
  cases="$cases
$(one ERROR "exit status $status without a failed case")"
fi

if [ "$color" = yes ]; then
  red='[0;31m' grn='[0;32m' blu='[1;34m' mgn='[0;35m' std='[m'
else
  red='' grn='' blu='' mgn='' std=''
fi
: >"$trs"
global=PASS
declare -A count=()
while IFS=$'\t' read -r res what why; do
  [ -n "$res" ] || continue
  count[$res]=$((${count[$res]:-0} + 1))
  echo ":test-result: $res $what" >>"$trs"
  case $res in
    FAIL | ERROR | XPASS) global=FAIL ;;
    SKIP) [ "$global" = PASS ] && global=SKIP ;;
  esac
  # Everything but a pass is named on the console, with its reason.
  case $res in
    PASS) ;;
    XFAIL) echo "${blu}XFAIL${std}: $name: $what" ;;
    SKIP) echo "${blu}SKIP${std}: $name: $what${why:+ -- $why}" ;;
    ERROR) echo "${mgn}ERROR${std}: $name: $what${why:+ -- $why}" ;;
    *) echo "${red}$res${std}: $name: $what${why:+ -- $why}" ;;
  esac
done <<<"$cases"

summary=""
for res in PASS FAIL SKIP ERROR XFAIL XPASS; do
  [ -n "${count[$res]:-}" ] && summary="$summary${summary:+, }${count[$res]} $res"
done
case $global in
  PASS) col=$grn ;; SKIP) col=$blu ;; *) col=$red ;;
esac
echo "${col}${global}${std}: $name ($summary)"
{
  echo
  printf '%s\n' "$cases" | awk -F '\t' 'NF { printf "%s: %s%s\n", $1, $2, $3 == "" ? "" : " -- " $3 }'
  echo "$global $name ($summary; exit status: $status)"
} >>"$log"
recheck=no copy=no
[ "$global" = FAIL ] && recheck=yes
[ "$global" != PASS ] && copy=yes
{
  echo ":global-test-result: $global"
  echo ":recheck: $recheck"
  echo ":copy-in-global-log: $copy"
} >>"$trs"
exit 0
