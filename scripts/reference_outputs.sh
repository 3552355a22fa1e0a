#!/usr/bin/env bash
# Writes the outputs a refactoring must leave bit for bit unchanged, with the
# rlvsim binary BIN, into OUT: the default mission, its point-mass flight, the
# NESC case 9 and a 20-run campaign. Compare two such folders with
# scripts/bit_for_bit.py OUT_A OUT_B.
set -euo pipefail
BIN=${1:?usage: reference_outputs.sh BIN OUT}
OUT=${2:?usage: reference_outputs.sh BIN OUT}
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$OUT"
"$BIN" run -o "$OUT/default.h5" >/dev/null
"$BIN" run --dynamics point_mass -o "$OUT/point_mass.h5" >/dev/null
"$BIN" run "$ROOT/validation/nesc/atmos_09.json" -o "$OUT/nesc_09.h5" >/dev/null
"$BIN" montecarlo -n 20 -j 2 -o "$OUT/campaign_20.h5" >/dev/null
echo "reference_outputs: wrote $OUT/{default,point_mass,nesc_09,campaign_20}.h5"
