#!/usr/bin/env bash
# Runs the same set of commands with two terramob binaries and compares
# their outputs byte for byte: the refactoring check ("behaviour unchanged").
# Inputs: the KRC drawbar tables of every bundled soil (multi-pass and not),
# grade on each, gonogo/uq on 100 units, doe designs, batch on a 20,000-point
# wide design and on 20,000 LHS points about KRC CGS dry, fit on the bundled
# bevameter data and the validation report's CSV tables.
#
# usage: bash scripts/compare-outputs.sh [--tolerance] OLD_CLI NEW_CLI [WORK_DIR]
# Exits 1 and lists the files that differ; 0 when every output is identical.
# With --tolerance, files that differ are compared number by number
# (scripts/compare-numbers.py: DP/W and other coefficients within 1e-6, depths
# within 1e-7 m, grades within 1e-4 %, speeds within 3.6e-4 km/h, axle forces
# within 1e-6 of the row's summed axle loads, other numbers within 1e-6
# relative, text equal): for two builds meant to agree to the solver
# tolerances, such as the vector and the scalar evaluation of the contact
# integrals (docs/MODEL.md W8).
set -euo pipefail

tolerance=0
if [[ "${1:-}" == "--tolerance" ]]; then
  tolerance=1
  shift
fi

old=$(readlink -f "$1")
new=$(readlink -f "$2")
work=${3:-$(mktemp -d "${TMPDIR:-/tmp}/terramob-compare.XXXXXX")}
repo_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo_dir"
mkdir -p "$work/in"

# Inputs, made once with the old binary.
"$old" doe --design sobol --n 20000 --ranges tests/data/ranges_wide.csv --seed 3 \
  --out "$work/in/wide.csv" 2>/dev/null
"$old" doe --design lhs --n 20000 --ranges tests/data/ranges_cgs.csv \
  --base-terrain krc_cgs_dry_2018_06_05 --seed 1 --out "$work/in/lhs.csv" 2>/dev/null
soils=$("$old" terrains | awk 'NR > 1 && $1 ~ /^krc_/ {print $1}')
{
  echo "unit_id,slope_pct,terrain_id"
  k=0
  for soil in $soils; do
    for slope in 0 5 10 20 30 45 60; do
      echo "u$k,$slope,$soil"; k=$((k + 1))
    done
  done
} > "$work/in/units.csv"
# uq spreads the slope by a cv (uncertainty_cgs.csv), which is an input error
# about a slope of 0 (FORMATS.md, uncertainty file): its units start at 1 %.
awk -F, 'BEGIN { OFS = "," } NR > 1 && $2 == 0 { $2 = 1 } { print }' \
  "$work/in/units.csv" > "$work/in/units_uq.csv"

run_all() {
  local cli=$1 out=$2
  mkdir -p "$out"
  for soil in $soils; do
    "$cli" drawbar --vehicle fed_alpha --terrain "$soil" --format csv --out "$out/drawbar_$soil.csv"
    "$cli" drawbar --vehicle fed_alpha --terrain "$soil" --no-multipass --format csv \
      --out "$out/drawbar_${soil}_nomp.csv"
    "$cli" grade --vehicle fed_alpha --terrain "$soil" --format csv > "$out/grade_$soil.csv"
  done
  "$cli" gonogo --vehicle fed_alpha --units "$work/in/units.csv" --out "$out/gonogo.csv" 2>/dev/null
  "$cli" uq --vehicle fed_alpha --units "$work/in/units_uq.csv" --samples 200 \
    --uncertainty tests/data/uncertainty_cgs.csv --seed 7 --out "$out/uq.csv" 2>/dev/null
  "$cli" batch --vehicle fed_alpha --points "$work/in/wide.csv" --out "$out/batch_wide.csv" 2>/dev/null
  "$cli" batch --vehicle fed_alpha --points "$work/in/lhs.csv" --out "$out/batch_lhs.csv" 2>/dev/null
  for design in lhs sobol; do
    "$cli" doe --design "$design" --n 64 --ranges tests/data/ranges_cgs.csv \
      --base-terrain krc_cgs_dry_2018_06_05 --seed 5 --out "$out/doe_$design.csv" 2>/dev/null
  done
  "$cli" fit pressure-sinkage --data tests/data/bevameter_cgs_dry_plates.csv > "$out/fit_ps.txt"
  "$cli" fit shear --data tests/data/bevameter_cgs_dry_shear.csv > "$out/fit_shear.txt"
  "$cli" fit repetitive --data tests/data/bevameter_cgs_dry_cycles.csv > "$out/fit_rep.txt"
  "$cli" vehicle --vehicle fed_alpha > "$out/vehicle.txt"
  "$cli" wheel --vehicle fed_alpha --terrain krc_fgs_wet_2018_06_05 --axle 1 --load-kN 20 \
    --slip 0.01,0.2,0.9 > "$out/wheel.txt"
  "$cli" report --vehicle fed_alpha --out "$out/report" >/dev/null 2>&1
  rm -f "$out/report/README.md"  # records the binary's revision; its tables are compared
}

run_all "$old" "$work/old"
run_all "$new" "$work/new"
if diff -r -q "$work/old" "$work/new"; then
  echo "compare-outputs: $(find "$work/new" -type f | wc -l) output files identical ($work)"
elif [[ $tolerance == 1 ]]; then
  if /usr/bin/python3 "$repo_dir/scripts/compare-numbers.py" "$work/old" "$work/new"; then
    echo "compare-outputs: outputs within tolerance ($work)"
  else
    echo "compare-outputs: outputs differ beyond tolerance ($work)" >&2
    exit 1
  fi
else
  echo "compare-outputs: outputs differ ($work)" >&2
  exit 1
fi
