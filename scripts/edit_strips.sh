#!/usr/bin/env bash
# Before-and-after strips of two edits on the shared photos (issue 10), to look at:
#   tiles/bricks10.png: a pattern edit (the bricks' rows doubled), and
#   wood/wood_desk.jpg: an albedo guide (a uniform red-brown),
# each strip `parent | edit preview (weights kept, no fine-tune) | fine-tuned edit [| guide]`,
# re-render above albedo. Captures at RES (256) for ITERS (300), edits of EDIT_ITERS (50).
# Writes OUT (default target/edit-strips): <name>.png strips and each step's swatch folders.
set -euo pipefail
cd "$(dirname "$0")/.."
swatch="${SWATCH:-${CARGO_TARGET_DIR:-target}/debug/swatch}"
photos="${SWATCH_PHOTOS:-../shared/photos}"
out="${OUT:-target/edit-strips}"
res="${RES:-256}"
iters="${ITERS:-300}"
edit_iters="${EDIT_ITERS:-50}"
mkdir -p "$out"
# ImageMagick composes the strips (a stand-in `convert` may shadow it on the PATH).
im="${IMAGEMAGICK:-/usr/bin/convert}"
if ! "$im" -version 2>/dev/null | grep -q ImageMagick; then
  apt-get install -y imagemagick >/dev/null
fi

panel() { # DIR LABEL OUTFILE: re-render over albedo, labelled
  "$im" "$1/render.png" "$1/albedo.png" -append \
    -background white -gravity north -splice 0x22 -pointsize 16 -annotate +0+3 "$2" "$3"
}

strip() { # NAME PHOTO CLASS EDIT-ARGS...
  local name="$1" photo="$2" class="$3"
  shift 3
  local dir="$out/$name"
  mkdir -p "$dir"
  [ -f "$dir/parent/material.swatch" ] ||
    "$swatch" capture "$photo" --class "$class" --res "$res" --iters "$iters" --out "$dir/parent"
  "$swatch" edit "$dir/parent/material.swatch" --photo "$photo" --iters "$edit_iters" \
    --out "$dir/edit" "$@"
  # The instant preview: the pattern edits drawn with the parent's weights.
  local preview=()
  for ((i = 1; i <= $#; i++)); do
    if [ "${!i}" = "--pattern" ]; then
      j=$((i + 1))
      preview+=(--pattern "${!j}")
    fi
  done
  "$swatch" render "$dir/parent/material.swatch" --size "$res" --out "$dir/preview" "${preview[@]}"
  local side
  side="$("$im" "$photo" -format '%[fx:min(w,h)]' info:)"
  "$im" "$photo" -gravity center -crop "${side}x${side}+0+0" \
    +repage -resize "${res}x${res}" "$dir/photo.png"
  "$im" "$dir/photo.png" -size "${res}x${res}" xc:white -append \
    -background white -gravity north -splice 0x22 -pointsize 16 -annotate +0+3 "photo" "$dir/p0.png"
  panel "$dir/parent" "parent" "$dir/p1.png"
  panel "$dir/preview" "edit preview" "$dir/p2.png"
  panel "$dir/edit" "fine-tuned ($edit_iters it)" "$dir/p3.png"
  "$im" "$dir"/p[0-3].png +append "$out/$name.png"
  echo "wrote $out/$name.png ($(jq -c '{patterns, guides, edited_patterns}' "$dir/edit/edit.json" 2>/dev/null || cat "$dir/edit/edit.json"))"
}

strip bricks10-rows "$photos/tiles/bricks10.png" tiles --pattern "${BRICK_EDIT:-4=bricks:rows=14}"
guide="$out/guide-red-brown.png"
"$im" -size 64x64 "xc:${GUIDE_COLOUR:-#9a3f22}" "$guide"
strip wood_desk-guide "$photos/wood/wood_desk.jpg" wood --guide-albedo "$guide"
