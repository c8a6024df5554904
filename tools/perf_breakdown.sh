#!/bin/bash
# Where a frame's GPU time goes: glint bench over scenes that add one cost at a time (the
# README's performance tables). Each line is the lowest median of three runs, since a shared host
# varies by +-20 % between runs. Run from the repository root after `cargo build --release`;
# B=path/to/glint compares another build.
[ -n "$XDG_RUNTIME_DIR" ] || { export XDG_RUNTIME_DIR=$(mktemp -d); }
B=${B:-target/release/glint}
A=${ASSETS:-assets}
BOX=$A/models/Box/glTF-Binary/Box.glb
TEX=$A/models/BoxTextured/glTF-Binary/BoxTextured.glb
HELMET=$A/models/DamagedHelmet/glTF-Binary/DamagedHelmet.glb
PARK=$A/environments/rooitou_park_1k/rooitou_park_1k.hdr
Q="--msaa 1 --no-shadows --no-ssao --frames 12"
FULL="--orbit 0,90,0.9"
DIR="--no-lights --light dir:0,-1,-1:3"
# Each row: the frame's lowest median and, after it, each pass's lowest median over the runs
# (glint bench's timestamps; passes under 0.2 ms left out).
run() {
  name="$1"; shift
  for i in 1 2 3; do
    $B bench "$@" 2>&1 | sed -nE 's/^ +frame, GPU +([0-9.]+) ms.*/frame \1/p; s/^    ([a-z][a-z -]*[a-z]) +([0-9.]+) ms .*/\1=\2/p' | sed -E 's/ /_/g; s/^frame_/frame /'
  done | awk -v name="$name" '
    /^frame / { if (!("frame" in best) || $2 < best["frame"]) best["frame"] = $2; next }
    { split($0, kv, "="); k = kv[1]; if (!(k in best)) order[n++] = k; if (!(k in best) || kv[2] < best[k]) best[k] = kv[2] }
    END {
      line = sprintf("%-44s %8.1f ms", name, best["frame"])
      for (i = 0; i < n; i++) if (best[order[i]] >= 0.2) { k = order[i]; gsub("_", " ", k); line = line sprintf("  %s %.1f", k, best[order[i]]) }
      print line
    }'
}
run "box far away (clear, tone map, submit)" $BOX --orbit 0,90,50 --env none $DIR $Q
run "box full view, 1 directional" $BOX $FULL --env none $DIR $Q
run "box full view, 1 point" $BOX $FULL --env none --no-lights --light point:0,0,1.5:3 $Q
run "box full view, 4 directional" $BOX $FULL --env none --no-lights --light dir:0,-1,-1:1 --light dir:0,-1,-1:1 --light dir:0,-1,-1:1 --light dir:0,-1,-1:1 $Q
run "box full view, IBL only (studio)" $BOX $FULL --env studio --no-lights $Q
run "box full view, 1 directional, msaa 4" $BOX $FULL --env none $DIR --msaa 4 --no-shadows --no-ssao --frames 12
run "box full view, 1 dir, shadow map cached" $BOX $FULL --env none $DIR --msaa 1 --no-ssao --frames 12
run "box full view, 1 dir, shadow map each frame" $BOX $FULL --env none $DIR --msaa 1 --no-ssao --shadow-refresh --frames 12
run "box full view, IBL + SSAO each frame" $BOX $FULL --env studio --no-lights --msaa 1 --no-shadows --ssao-refresh --frames 12
run "textured box full view, 1 directional" $TEX $FULL --env none $DIR $Q
run "box far away, skybox (studio)" $BOX --orbit 0,90,50 --env studio --no-lights --skybox $Q
run "helmet, park, msaa 1, no SSAO" $HELMET --orbit 0,90,2 --fov 45 --env $PARK $Q
run "helmet, park, msaa 1, SSAO each frame" $HELMET --orbit 0,90,2 --fov 45 --env $PARK --msaa 1 --no-shadows --ssao-refresh --frames 12
run "helmet, park, msaa 4, no SSAO" $HELMET --orbit 0,90,2 --fov 45 --env $PARK --msaa 4 --no-shadows --no-ssao --frames 12
run "helmet, park, msaa 4, SSAO each frame" $HELMET --orbit 0,90,2 --fov 45 --env $PARK --msaa 4 --no-shadows --ssao-refresh --frames 12
