#!/usr/bin/env bash
# A W2 sweep of the paper's case as a Slurm job array: one maximum-payload search per task.
#   VALUES="0 0.001 0.003 0.01 0.03 0.1 0.3 1" sbatch --array=0-7 docs/sweep-slurm.sh
# Environment: VALUES (space separated), KEY (default weights.W2), PROJECT, COSTATES
# (paper or exact), OUT (folder for the per-point JSON, default out). Merge afterwards:
#   cat out/point-*.json > sweep.jsonl
#SBATCH --job-name=payload-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=00:15:00
#SBATCH --output=out/slurm-%A_%a.log
set -euo pipefail

KEY="${KEY:-weights.W2}"
PROJECT="${PROJECT:-models/twolink/twolink.json}"
COSTATES="${COSTATES:-paper}"
OUT="${OUT:-out}"
read -r -a values <<< "${VALUES:?set VALUES to the swept values}"
index="${SLURM_ARRAY_TASK_ID:?run as a Slurm array task}"
value="${values[$index]:?no value for array index $index}"

mkdir -p "$OUT"
tmp="$OUT/.point-$index.json.tmp"
# One JSON object per point; the swept key and value are added so the lines merge cleanly.
payload-cli maxpayload "$PROJECT" --set "$KEY=$value" --set "solver.costates=\"$COSTATES\"" --json \
  | python3 -c 'import json,sys; j=json.load(sys.stdin); j["key"]=sys.argv[1]; j["value"]=json.loads(sys.argv[2]); print(json.dumps(j))' \
    "$KEY" "$value" > "$tmp" || status=$?
mv "$tmp" "$OUT/point-$index.json"  # the line is kept even when the search found nothing (exit 1)
exit "${status:-0}"
