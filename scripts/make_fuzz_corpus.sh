#!/usr/bin/env bash
# Rebuilds the fuzz targets' seed corpus (fuzz/corpus/<target>/) from data/: small real files of
# every kind each reader takes. Needs the normal build (build/cli/celkit) and oiiotool
# (Debian's openimageio-tools). The corpus is committed; run this only to change it.
set -euo pipefail
cd "$(dirname "$0")/.."
C=build/cli/celkit
OUT=fuzz/corpus
rm -rf "$OUT" && mkdir -p "$OUT"
tmp=$(mktemp -d) && trap 'rm -rf "$tmp"' EXIT
seed() { mkdir -p "$OUT/$1" && cat > "$OUT/$1/$2"; }
# A seed whose first byte picks the format (fuzz_image, fuzz_labels, fuzz_layer_partition).
prefixed() { mkdir -p "$OUT/$1" && { printf "\\x$(printf %02x "$3")"; cat "$4"; } > "$OUT/$1/$2"; }

# Stroke graphs: the kid's line art cut to 96 x 96 around an eye, vectorized; and a jostc key's.
oiiotool data/kid/lineart/frame_0000.png --cut 96x96+200+150 -o "$tmp/eye.png"
"$C" vectorize "$tmp/eye.png" -o "$tmp/eye.json" > /dev/null
seed stroke_graph eye.json < "$tmp/eye.json"
oiiotool data/jostc/clean/raster/2-0.png --cut 120x120+150+40 -o "$tmp/finger.png"
"$C" vectorize "$tmp/finger.png" -o "$tmp/finger.json" > /dev/null
seed stroke_graph finger.json < "$tmp/finger.json"

# SVG: the first three outlines of the kid's true centrelines, and a jostc key's first path.
{ head -1 data/kid/vector_gt/frame_0000_centerlines.svg; sed -n 2,4p data/kid/vector_gt/frame_0000_centerlines.svg; echo "</svg>"; } | seed svg kid.svg
{ head -c 2000 data/jostc/clean/svg/2-0.svg | sed -n '1,/<\/path>\|\/>/p'; echo "</svg>"; } | seed svg jostc.svg

# Timing charts.
printf '0.25,0.5,0.75' | seed timing list
printf 'even:3' | seed timing even
printf 'slow-in-out:4' | seed timing slow

# Images, 0 png, 1 tif, 2 jpg, 3 exr, 4 bmp, 5 pnm (fuzz_image's order), small crops of data/.
oiiotool data/kid/rgba/frame_0000.png --cut 6x5+250+300 -o "$tmp/rgba.png"
oiiotool data/kid/lineart/frame_0000.png --cut 1x7+250+300 -d uint16 -o "$tmp/grey16.png"
oiiotool data/kid/rgba/frame_0000.png --cut 4x4+250+300 -d float -o "$tmp/float.tif"
oiiotool data/kid/rgba/frame_0000.png --cut 8x8+250+300 --ch R,G,B --eraseattrib ".*" -o "$tmp/small.jpg"
oiiotool data/kid/rgba/frame_0000.png --cut 3x3+250+300 -d half -o "$tmp/half.exr"
oiiotool data/kid/rgba/frame_0000.png --cut 5x3+250+300 --ch R,G,B -o "$tmp/small.bmp"
oiiotool data/kid/lineart/frame_0000.png --cut 4x4+250+300 -o "$tmp/small.pnm"
prefixed image rgba.png 0 "$tmp/rgba.png"
prefixed image grey16.png 0 "$tmp/grey16.png"
prefixed image float.tif 1 "$tmp/float.tif"
prefixed image small.jpg 2 "$tmp/small.jpg"
prefixed image half.exr 3 "$tmp/half.exr"
prefixed image small.bmp 4 "$tmp/small.bmp"
prefixed image small.pnm 5 "$tmp/small.pnm"

# Tween edits with every field, and skeletons.
seed tween_edits all.json <<'JSON'
{"timing": "even:3", "seeds": [[0, 1]], "remove": {"a": [2], "b": [3]}, "lasso": [[0, 0], [50, 0], [50, 50]],
 "salient_points": [{"a": [10, 10], "b": [12, 11]}], "trajectories": [[[1, 1], [5, 3], [9, 9]]],
 "occlusions": [{"key": "a", "points": [[0, 0], [20, 20]], "visible": [false, true]}],
 "breakdown": {"t": 0.5, "key": "b.json"}, "attach": {"12": "forearm", "13": ["arm", "hand"]}}
JSON
seed skeleton arm.json < data/jostc/clean/skeletons/2-0.json
seed skeleton kid.json < data/kid/skeletons/frame_0000.json
seed skeleton paths.json <<'JSON'
{"joints": [{"id": "a", "x": 0, "y": 0}, {"id": "b", "x": 10, "y": 0}],
 "bones": [{"id": "ab", "joints": ["a", "b"]}], "paths": {"b": [[10, 0], [5, 5], [0, 10]]}}
JSON

# Calm edits: motion pins.
seed calm_edits pins.json <<'JSON'
{"pins": [{"from_frame": "frame_0000", "to_frame": "frame_0007", "from": [300, 400], "to": [302.5, 398]},
          {"from_frame": "frame_0007", "to_frame": "frame_0014", "from": [10, 20], "to": [11, 20]}]}
JSON

# Contour edits; layer partitions (labels 0, names 1).
seed contour_edits all.json <<'JSON'
{"layers": {"1": {"icp_pairs": [[[10, 10], [12, 11]], [[40, 10], [42, 12]]], "constraints": [{"t": 0.5, "point": [20, 30]}]}}}
JSON
oiiotool data/kid/layers/frame_0000.png --resize 18x32 -o "$tmp/layers.png"
prefixed layer_partition labels.png 0 "$tmp/layers.png"
prefixed layer_partition names.json 1 data/kid/layers/layers.json

# Labels for 64 x 48 frames: a scribble (0) and points (1); a model trained on the kid's scan.
oiiotool data/kid/scanned/scribbles/frame_0000.png --resize 64x48 -o "$tmp/scribble.png"
prefixed labels scribble.png 0 "$tmp/scribble.png"
printf '{"character": [[10, 10], [20, 12]], "background": [[60, 40]]}' > "$tmp/points.json"
prefixed labels points.json 1 "$tmp/points.json"
"$C" segment train --frame data/kid/scanned/frames/frame_0000.jpg --labels data/kid/scanned/scribbles/frame_0000.png \
  --max-samples 12 --folds 2 --grid coarse-to-fine -o "$tmp/model.json" > /dev/null
seed model kid.json < "$tmp/model.json"
du -sh "$OUT"
