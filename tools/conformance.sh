#!/usr/bin/env bash
# Renders every shared sample model at 512x512 with the same camera rule (the model's glTF
# camera 0, else the auto-framed front view) and the same default lights, and writes the
# images plus a Markdown table to target/conformance/. Compare each image with the model's
# screenshot/ folder by eye.
#   usage: tools/conformance.sh [ASSETS]   (default: the repository's assets/)
set -euo pipefail
cd "$(dirname "$0")/.."
assets="${1:-assets}"
out=target/conformance
mkdir -p "$out"
cargo build --release --quiet
glint=target/release/glint
export GLINT_VALIDATION="${GLINT_VALIDATION:-1}"
table="$out/README.md"
{
  echo "# Conformance run ($(date -u +%Y-%m-%dT%H:%MZ), $($glint --version))"
  echo
  echo "| model | file | status | load ms | upload ms | frame ms | triangles | draws | warnings | unsupported extensions |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
} > "$table"
find "$assets/models" \( -name '*.gltf' -o -name '*.glb' \) | sort | while read -r file; do
  model=$(basename "$(dirname "$(dirname "$file")")")
  variant=$(basename "$(dirname "$file")")
  name="${model}-${variant}"
  png="$out/$name.png"
  info=$($glint info "$file" 2>&1) || true
  triangles=$(sed -n 's/.*triangles \([0-9]*\).*/\1/p' <<<"$info" | head -1)
  draws=$(sed -n 's/.*draws \([0-9]*\).*/\1/p' <<<"$info" | head -1)
  warnings=$(sed -n 's/.*warnings \([0-9]*\).*/\1/p' <<<"$info" | head -1)
  unsupported=$(grep -o '[A-Za-z_]* (NOT supported)' <<<"$info" | sed 's/ (NOT supported)//' | sort -u | tr '\n' ' ' || true)
  if stats=$($glint render "$file" -o "$png" --size 512x512 --background 0.18,0.18,0.18 --stats 2>"$out/$name.log"); then
    status=ok
    field() { sed -n "s/.*\"$1\":\([0-9.]*\).*/\1/p" <<<"$stats"; }
    load=$(field load_ms); upload=$(field upload_ms); frame=$(field frame_ms)
  else
    status="FAILED: $(tail -1 "$out/$name.log")"
    load=-; upload=-; frame=-
  fi
  echo "| $model | $variant/$(basename "$file") | $status | $load | $upload | $frame | ${triangles:-?} | ${draws:-?} | ${warnings:-?} | ${unsupported:-none} |" >> "$table"
  echo "$name: $status"
done
echo "wrote $table"
