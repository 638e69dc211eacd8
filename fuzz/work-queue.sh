#!/usr/bin/env bash
# Two lanes of 10-minute runs (the machine is shared: at most two fuzzers at a time).
cd "$(dirname "$0")"
lane() { for t in "$@"; do echo "== $t start $(date -u +%T)"; ./run.sh "$t" 600; echo "== $t end $(date -u +%T)"; done; }
lane model_file stl area_pack daa_conf encounter_jsonl catalog > work/lane1.log 2>&1 &
lane encounter_toml obj degas_csv daa_file scripted_json > work/lane2.log 2>&1 &
wait
