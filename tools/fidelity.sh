#!/usr/bin/env bash
# Scores `glint render` on the 32 Khronos render-fidelity scenarios in assets/fidelity/ against
# their path-traced (Blender Cycles) goldens, next to four real-time renderers, and prints the
# summary beside the previous run's. A benchmark, not a test: run it before and after every
# shading change and report both medians (lower dB = closer to Cycles).
#   usage: tools/fidelity.sh [--only khronos-Box,khronos-Duck] [other run_fidelity.py options]
# The scenarios are rendered by one `glint batch` (pipelines compiled and environments baked
# once; the images are those `glint render` draws, byte for byte), then scored by the harness.
# GLINT_FIDELITY_PROCESSES=1 runs the harness's own `glint render` per scenario instead, and so
# do --cmd, --dry-run, --list and --no-render; --bin and --jobs (default 2) apply to the batch too.
# Results: target/fidelity/latest/ (results.csv, summary.txt, renders/,
# thumbs/, logs/, batch.json); the run before it is kept in target/fidelity/previous/.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! python3 -c 'import numpy, PIL' 2>/dev/null; then
  echo "fidelity.sh: installing numpy and Pillow for the harness (pip --user)" >&2
  python3 -m pip install --user --quiet numpy pillow
fi

cargo build --release --quiet
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"

out=target/fidelity
mkdir -p "$out"
if [ -d "$out/latest" ]; then
  rm -rf "$out/previous"
  mv "$out/latest" "$out/previous"
fi

harness=(python3 assets/fidelity/run_fidelity.py --bin target/release/glint --out "$out/latest")
batch=1
for arg in "$@"; do
  case "$arg" in --cmd | --cmd=* | --dry-run | --list | --no-render) batch=0 ;; esac
done
[ "${GLINT_FIDELITY_PROCESSES:-0}" = 1 ] && batch=0
if [ "$batch" = 1 ]; then
  # The harness's command lines, as one batch manifest; the harness then scores what it rendered.
  mkdir -p "$out/latest/batch"
  "${harness[@]}" "$@" --dry-run | python3 -c '
import json, shlex, sys
jobs = []
for line in sys.stdin:
    argv = shlex.split(line)
    if len(argv) < 3 or argv[1] != "render":
        continue
    job, i = {"scene": argv[2]}, 3
    while i < len(argv):
        key = argv[i].lstrip("-")
        key = "output" if key == "o" else key
        if i + 1 < len(argv) and not argv[i + 1].startswith("--"):
            job[key], i = argv[i + 1], i + 2
        else:
            job[key], i = True, i + 1
    name = job["output"].rsplit("/", 1)[-1]
    job["name"], job["output"] = name[:-4], sys.argv[1] + "/" + name
    jobs.append(job)
    program = argv[0]
json.dump({"jobs": jobs}, sys.stdout, indent=1)
with open(sys.argv[2], "w") as f:
    f.write(program if jobs else "target/release/glint")
' "$out/latest/batch" "$out/latest/batch.bin" > "$out/latest/batch.json"
  # The harness's --jobs (renderer processes) becomes the batch's workers; by default two, so
  # that one job's loading, pipeline compiles and PNG encoding overlap another's drawing.
  workers=2
  previous=""
  for arg in "$@"; do
    [ "$previous" = --jobs ] && workers="$arg"
    case "$arg" in --jobs=*) workers="${arg#--jobs=}" ;; esac
    previous="$arg"
  done
  started=$(date +%s.%N)
  status=0
  "$(cat "$out/latest/batch.bin")" batch "$out/latest/batch.json" --jobs "$workers" \
    --report "$out/latest/batch-report.json" > "$out/latest/batch.log" 2>&1 || status=$?
  seconds=$(python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.1f}')" "$started" "$(date +%s.%N)")
  if [ "$status" != 0 ]; then
    tail -5 "$out/latest/batch.log" >&2
    echo "fidelity.sh: glint batch failed (exit $status; full log: $out/latest/batch.log); its missing renders count as losses" >&2
  fi
  echo "fidelity.sh: $(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["jobs"]))' "$out/latest/batch.json") scenarios through one glint batch in $seconds s" >&2
  set -- "$@" --cmd 'cp '"$out/latest/batch"'/{name}.png {out_png}'
fi
"${harness[@]}" "$@" > "$out/latest.log" 2>&1 || {
  tail -20 "$out/latest.log" >&2
  echo "fidelity.sh: the harness failed (full log: $out/latest.log)" >&2
  exit 1
}

python3 - "$out/latest/results.csv" "$out/previous/results.csv" <<'EOF'
import csv, statistics, sys
from pathlib import Path

def load(path):
    p = Path(path)
    return {r["scenario"]: r for r in csv.DictReader(p.open())} if p.exists() else {}

now, before = load(sys.argv[1]), load(sys.argv[2])
num = lambda v: float(v) if v not in ("", None) else float("nan")
failed = [n for n, r in now.items() if r["status"] != "ok"]
print(f"{'scenario':38} {'ours dB':>8} {'previous':>9} {'change':>7} {'Filament':>9} {'closer than Filament':>21}")
for name in sorted(now, key=lambda n: num(now[n]["ours_vs_ref_db"])):
    r = now[name]
    ours, filament = num(r["ours_vs_ref_db"]), num(r["peer_filament_vs_ref_db"])
    prev = num(before[name]["ours_vs_ref_db"]) if name in before else float("nan")
    change = f"{ours - prev:+7.2f}" if prev == prev else "       "
    prev_text = f"{prev:9.2f}" if prev == prev else "        -"
    print(f"{name:38} {ours:8.2f} {prev_text} {change} {filament:9.2f} {'yes' if ours < filament else 'no':>21}")

def summary(rows):
    ours = [num(r["ours_vs_ref_db"]) for r in rows.values() if r["status"] == "ok"]
    beats = sum(num(r["ours_vs_ref_db"]) < num(r["peer_filament_vs_ref_db"]) for r in rows.values() if r["status"] == "ok")
    return (statistics.median(ours) if ours else float("nan")), beats, len(rows)

median, beats, count = summary(now)
line = f"median {median:.2f} dB over {count} scenarios, closer than Filament in {beats}"
if before:
    m0, b0, c0 = summary(before)
    line += f"   (previous run: median {m0:.2f} dB, closer than Filament in {b0} of {c0})"
peers = {p: statistics.median(num(r[f"peer_{p}_vs_ref_db"]) for r in now.values())
         for p in ("filament", "model-viewer", "gltf-sample-viewer", "babylon")}
print()
print(line)
print("peers' medians: " + ", ".join(f"{p} {m:.2f}" for p, m in peers.items()))
if failed:
    print(f"FAILED renders ({len(failed)}): {', '.join(failed)} (see the logs/ folder)")
    sys.exit(1)
EOF
