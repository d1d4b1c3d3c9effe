#!/usr/bin/env bash
# The MPI driver of batch, uq and map (docs/SCALING.md), run as CTest tests
# (label mpi) in a build with TERRAMOB_WITH_MPI:
#   batch_identity     mpirun -n 1, 2 and 3 with several --threads and
#                      --block-rows: OUT byte for byte the one-process OUT
#   uq_identity        the same for uq (--out FILE and stdout, --block-units)
#   batch_kill_resume  rank 1 killed (SIGKILL) mid-run: non-zero exit, a
#                      message, no OUT, OUT.partial kept; --resume under MPI
#                      then ends byte for byte the one-process OUT
#   uq_kill            rank 2 killed mid-run: non-zero exit, a message, no
#                      OUT and no temporary file left
#   map_identity       map (terramob-map) of a small synthetic area with
#                      realisations on 1 process, then on 3 and 2 ranks with
#                      several --threads and --block-tasks: every file of
#                      DIR byte for byte the one-process DIR's
#   map_kill           rank 1 killed while the ranks build the unit tables:
#                      non-zero exit, a message, no DIR, no DIR.partial-PID
#
# usage: mpi_test.sh CASE TERRAMOB_CLI MPIEXEC   (from the source directory)
set -euo pipefail

case_name=$1
cli=$2
mpiexec=$3
# Root (CI) needs --allow-run-as-root; 3 ranks on 2 cores need --oversubscribe.
# A killed rank's job: Open MPI sends the others SIGTERM, then SIGKILL after
# odls_base_sigkill_timeout s (default 1); beside other tests on 2 cores rank
# 0 may not run its handler within 1 s (docs/SCALING.md, "Failures").
mpirun=("$mpiexec" --allow-run-as-root --oversubscribe --mca odls_base_sigkill_timeout 5)
work=$(mktemp -d "${TMPDIR:-/tmp}/terramob-mpi-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
# Open MPI's session directory (ompi.HOST.UID) under this test's own
# directory: two mpiruns sharing one under /tmp raced, one removing it while
# the other made its pid directory in it ("orte_session_dir failed").
mkdir "$work/tmp"
export TMPDIR="$work/tmp"

fail() {
  echo "FAIL ($case_name): $*" >&2
  exit 1
}

same() {  # same FILE REFERENCE WHAT
  cmp -s "$1" "$2" || fail "$3: $1 differs from the one-process output $2"
  echo "ok: $3"
}

points() {  # points N FILE: a Latin hypercube about KRC CGS dry
  "$cli" doe --design lhs --n "$1" --ranges tests/data/ranges_cgs.csv \
    --base-terrain krc_cgs_dry_2018_06_05 --seed 11 --out "$2" 2>/dev/null
}

units() {  # units FILE: 60 units, four soils, slopes 1 to 60 % (none 0: uncertainty_cgs.csv spreads the slope)
  local soils=(krc_cgs_dry_2018_06_05 krc_fgs_dry_2018_06_05 krc_fgs_wet_2018_06_05
    krc_2ns_sand_2018_06_01)
  {
    echo "unit_id,slope_pct,terrain_id"
    for k in $(seq 0 59); do echo "u$k,$((k + 1)),${soils[$((k % 4))]}"; done
  } >"$1"
}

# The waits below are bounds, not timings: on a loaded machine (CI runs
# other tests beside these) mpirun and its ranks can take many seconds to
# start, so each waits up to about a minute and goes on as soon as it may.
wait_tries=3000  # x 0.02 s

# The PID of MPI rank $2 among the children of mpirun (PID $1); waits for it.
rank_pid() {
  local tries pid
  for tries in $(seq 1 "$wait_tries"); do
    for pid in $(pgrep -P "$1" || true); do
      if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
        echo "$pid"
        return 0
      fi
    done
    sleep 0.02
  done
  return 1
}

# A small synthetic area of operation (examples/area_of_operation: KRC soils,
# a road, a lake as nodata): SIZE x SIZE pixels of 20 m into DIR.
area() {  # area DIR SIZE
  /usr/bin/python3 examples/area_of_operation/make_inputs.py "$1" --size "$2" --pixel-m 20 \
    >/dev/null
}

same_dir() {  # same_dir DIR REFERENCE WHAT: the same files, each byte for byte
  [[ -d "$1" ]] || fail "$3: $1 was not written"
  [[ "$(cd "$1" && ls)" == "$(cd "$2" && ls)" ]] || fail "$3: $1 holds other files than $2"
  local f
  for f in "$2"/*; do
    cmp -s "$f" "$1/$(basename "$f")" || fail "$3: $1/$(basename "$f") differs from $f"
  done
  echo "ok: $3 ($(ls "$2" | wc -l) files)"
}

batch_args=(batch --vehicle fed_alpha)
map_args=(map --vehicle fed_alpha --legend examples/area_of_operation/legend.csv
  --uncertainty examples/area_of_operation/uncertainty.csv --seed 3)
uq_args=(uq --vehicle fed_alpha --samples 40 --uncertainty tests/data/uncertainty_cgs.csv --seed 5)

case "$case_name" in
  batch_identity)
    points 1500 "$work/p.csv"
    "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$work/one.csv" --threads 2
    "${mpirun[@]}" -n 3 "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$work/n3.csv" \
      --threads 1 --block-rows 7
    same "$work/n3.csv" "$work/one.csv" "batch, 3 ranks x 1 thread, blocks of 7 rows"
    "${mpirun[@]}" -n 2 "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$work/n2.csv" \
      --threads 2 --block-rows 1
    same "$work/n2.csv" "$work/one.csv" "batch, 2 ranks x 2 threads, blocks of 1 row"
    "${mpirun[@]}" -n 1 "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$work/n1.csv" \
      --threads 1
    same "$work/n1.csv" "$work/one.csv" "batch, 1 rank x 1 thread"
    [[ ! -e "$work/n3.csv.partial" ]] || fail "OUT.partial left after a complete run"
    ;;
  uq_identity)
    units "$work/units.csv"
    "$cli" "${uq_args[@]}" --units "$work/units.csv" --out "$work/one.csv" --threads 2
    "${mpirun[@]}" -n 3 "$cli" "${uq_args[@]}" --units "$work/units.csv" --out "$work/n3.csv" \
      --threads 1
    same "$work/n3.csv" "$work/one.csv" "uq, 3 ranks x 1 thread, automatic blocks"
    "${mpirun[@]}" -n 2 "$cli" "${uq_args[@]}" --units "$work/units.csv" --threads 2 \
      --block-units 1 >"$work/n2.csv"
    same "$work/n2.csv" "$work/one.csv" "uq to stdout, 2 ranks x 2 threads, blocks of 1 unit"
    # --samples-out: the sample lines travel with their blocks; the same file.
    "$cli" "${uq_args[@]}" --units "$work/units.csv" --out "$work/s_one.csv" --threads 2 \
      --samples-out "$work/samples_one.csv"
    "${mpirun[@]}" -n 3 "$cli" "${uq_args[@]}" --units "$work/units.csv" --out "$work/s_n3.csv" \
      --threads 1 --block-units 1 --samples-out "$work/samples_n3.csv"
    same "$work/s_n3.csv" "$work/one.csv" "uq with --samples-out, 3 ranks: the same summary"
    same "$work/samples_n3.csv" "$work/samples_one.csv" "uq --samples-out, 3 ranks x 1 thread"
    # Inline terrains and quoted fields holding commas, re-read by the other ranks
    # (no slope spread: units_mixed.csv has a unit at slope 0, about which a cv is an error).
    grep -v '^slope_pct' tests/data/uncertainty_cgs.csv >"$work/terrain_only.csv"
    mixed_args=(uq --vehicle fed_alpha --samples 40 --uncertainty "$work/terrain_only.csv" --seed 5)
    "$cli" "${mixed_args[@]}" --units tests/data/units_mixed.csv --out "$work/mixed_one.csv"
    "${mpirun[@]}" -n 3 "$cli" "${mixed_args[@]}" --units tests/data/units_mixed.csv \
      --out "$work/mixed_n3.csv" --threads 1 --block-units 1
    same "$work/mixed_n3.csv" "$work/mixed_one.csv" "uq of inline and quoted units, 3 ranks"
    ;;
  batch_kill_resume)
    points 10000 "$work/p.csv"
    "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$work/one.csv" --threads 2
    out=$work/killed.csv
    "${mpirun[@]}" -n 3 "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$out" \
      --threads 1 --block-rows 16 2>"$work/killed.err" &
    job=$!
    victim=$(rank_pid "$job" 1) || fail "rank 1 never started"
    # Kill once rank 0 has written some rows (the header and at least one block).
    for tries in $(seq 1 "$wait_tries"); do
      [[ -f "$out.partial" && $(wc -l <"$out.partial") -gt 1 ]] && break
      sleep 0.02
    done
    kill -9 "$victim"
    code=0
    wait "$job" || code=$?
    cat "$work/killed.err"
    [[ $code -ne 0 ]] || fail "the job whose rank 1 was killed exited 0"
    [[ ! -e "$out" ]] || fail "the killed job left its final output $out"
    [[ -f "$out.partial" ]] || fail "the killed job left no $out.partial to resume"
    rows=$(($(wc -l <"$out.partial") - 1))
    [[ $rows -lt 10000 ]] || fail "rank 1 was killed after the last row"
    grep -q -- "--resume" "$work/killed.err" || fail "no message telling to resume"
    echo "ok: killed rank 1: exit $code, $rows rows kept in OUT.partial, no OUT"
    "${mpirun[@]}" -n 3 "$cli" "${batch_args[@]}" --points "$work/p.csv" --out "$out" \
      --threads 1 --block-rows 16 --resume
    same "$out" "$work/one.csv" "batch --resume under MPI after the kill"
    [[ ! -e "$out.partial" ]] || fail "OUT.partial left after the resumed run"
    ;;
  uq_kill)
    units "$work/units.csv"
    out=$work/killed.csv
    "${mpirun[@]}" -n 3 "$cli" uq --vehicle fed_alpha --samples 2000 \
      --uncertainty tests/data/uncertainty_cgs.csv --units "$work/units.csv" --threads 1 \
      --block-units 1 --out "$out" --samples-out "$work/killed_samples.csv" \
      2>"$work/killed.err" &
    job=$!
    victim=$(rank_pid "$job" 2) || fail "rank 2 never started"
    for tries in $(seq 1 "$wait_tries"); do  # rank 0 has opened its temporary output
      compgen -G "$out.tmp.*" >/dev/null && break
      sleep 0.02
    done
    sleep 0.5
    kill -9 "$victim"
    code=0
    wait "$job" || code=$?
    cat "$work/killed.err"
    [[ $code -ne 0 ]] || fail "the job whose rank 2 was killed exited 0"
    [[ ! -e "$out" ]] || fail "the killed job left its output $out"
    ! compgen -G "$out.tmp.*" >/dev/null || fail "the killed job left a temporary file"
    [[ ! -e "$work/killed_samples.csv" ]] || fail "the killed job left its samples file"
    ! compgen -G "$work/killed_samples.csv.tmp.*" >/dev/null ||
      fail "the killed job left the samples file's temporary file"
    grep -q "was not written" "$work/killed.err" || fail "no message naming the missing output"
    echo "ok: killed rank 2: exit $code, no output, no temporary file"
    ;;
  map_identity)
    area "$work/area" 40
    inputs=(--units-raster "$work/area/units.tif" --dem "$work/area/dem.tif" --samples 12)
    "$cli" "${map_args[@]}" "${inputs[@]}" --threads 2 --out "$work/one"
    "${mpirun[@]}" -n 3 "$cli" "${map_args[@]}" "${inputs[@]}" --threads 1 --block-tasks 5 \
      --out "$work/n3" 2>"$work/n3.err"
    same_dir "$work/n3" "$work/one" "map, 3 ranks x 1 thread, blocks of 5 profiles"
    grep -q "terramob map: 3 MPI ranks" "$work/n3.err" || fail "no MPI summary line"
    "${mpirun[@]}" -n 2 "$cli" "${map_args[@]}" "${inputs[@]}" --threads 2 --out "$work/n2"
    same_dir "$work/n2" "$work/one" "map, 2 ranks x 2 threads, automatic blocks"
    # A heading (cross_slope_pct.tif), both directions, one rank.
    more=(--heading-deg 30 --direction both --units-raster "$work/area/units.tif"
      --dem "$work/area/dem.tif")
    "$cli" map --vehicle fed_alpha --legend examples/area_of_operation/legend.csv "${more[@]}" \
      --out "$work/h_one"
    "${mpirun[@]}" -n 3 "$cli" map --vehicle fed_alpha \
      --legend examples/area_of_operation/legend.csv "${more[@]}" --threads 1 --out "$work/h_n3"
    same_dir "$work/h_n3" "$work/h_one" "map with a heading, both ways, 3 ranks"
    ! compgen -G "$work/*.partial-*" >/dev/null || fail "a partial directory left"
    ;;
  map_kill)
    area "$work/area" 24
    out=$work/killed
    "${mpirun[@]}" -n 3 "$cli" "${map_args[@]}" --units-raster "$work/area/units.tif" \
      --dem "$work/area/dem.tif" --samples 1500 --threads 1 --block-tasks 1 --out "$out" \
      2>"$work/killed.err" &
    job=$!
    victim=$(rank_pid "$job" 1) || fail "rank 1 never started"
    for tries in $(seq 1 "$wait_tries"); do  # rank 0 has made its partial directory
      compgen -G "$out.partial-*" >/dev/null && break
      sleep 0.02
    done
    compgen -G "$out.partial-*" >/dev/null || fail "rank 0 never made its partial directory"
    sleep 0.5
    kill -9 "$victim"
    code=0
    wait "$job" || code=$?
    cat "$work/killed.err"
    [[ $code -ne 0 ]] || fail "the job whose rank 1 was killed exited 0"
    [[ ! -e "$out" ]] || fail "the killed job left its output directory $out"
    ! compgen -G "$out.partial-*" >/dev/null || fail "the killed job left its partial directory"
    grep -q "was not written" "$work/killed.err" || fail "no message naming the missing output"
    echo "ok: killed rank 1: exit $code, no directory, no partial directory"
    ;;
  *)
    fail "unknown case"
    ;;
esac
