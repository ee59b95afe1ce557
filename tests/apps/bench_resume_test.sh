#!/usr/bin/env bash
# A bench run killed mid-way (SIGKILL, plus a half-written last line) and restarted with
# --resume finishes without redoing the episodes it had, and summarises all of them.
#   bench_resume_test.sh OMNIUMI_BINARY SUITE_FILE WORK_DIR
set -euo pipefail
bin=$1 suite=$2 dir=$3/resume.$$
rm -rf "$dir"
"$bin" bench --suite "$suite" --episodes 3 --threads 1 --out "$dir" 2>"$dir.log1" >/dev/null &
pid=$!
for _ in $(seq 600); do
  [ -f "$dir/episodes.jsonl" ] && [ "$(wc -l <"$dir/episodes.jsonl")" -ge 2 ] && break
  sleep 0.1
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
before=$(wc -l <"$dir/episodes.jsonl")
[ "$before" -ge 2 ] && [ "$before" -lt 6 ] || { echo "FAIL: $before episodes before the kill"; exit 1; }
head -n "$before" "$dir/episodes.jsonl" >"$dir.before"
[ ! -f "$dir/summary.json" ] || { echo "FAIL: summary written by a killed run"; exit 1; }
printf '{"row": "half a li' >>"$dir/episodes.jsonl"   # a crash mid-write
if "$bin" bench --suite "$suite" --episodes 3 --threads 1 --out "$dir" >/dev/null 2>"$dir.log2"; then
  echo "FAIL: an existing run was overwritten without --resume"; exit 1
fi
"$bin" bench --suite "$suite" --episodes 3 --threads 1 --out "$dir" --resume >"$dir.out" 2>"$dir.log3"
grep -q "($before done before)" "$dir.log3" || { echo "FAIL: resume did not skip"; cat "$dir.log3"; exit 1; }
ran=$(grep -c '^bench: \[' "$dir.log3")
[ "$ran" -eq $((6 - before)) ] || { echo "FAIL: resume ran $ran episodes, expected $((6 - before))"; exit 1; }
head -n "$before" "$dir/episodes.jsonl" | cmp -s - "$dir.before" || { echo "FAIL: finished episodes changed"; exit 1; }
/usr/bin/python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
recs = [json.loads(l) for l in open(f"{d}/episodes.jsonl")]
ords = sorted(r["ordinal"] for r in recs)
assert ords == list(range(6)), f"episodes {ords}"
s = json.load(open(f"{d}/summary.json"))
assert s["complete"] and s["episodes"] == 6, s
print("resume: ok,", len(recs), "episodes")
PY
rm -rf "$dir" "$dir".*
