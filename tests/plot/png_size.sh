#!/usr/bin/env bash
# Renders an SVG of hsfanim plot to PNG with librsvg and checks the PNG: its
# signature, an IHDR chunk first, a width and height equal to the SVG's
# width and height attributes, and an IDAT chunk with data.
#   png_size.sh HSFANIM INPUT.xml WORKDIR [plot options...]
# Exits 77 (ctest SKIP_RETURN_CODE) when rsvg-convert is not installed.
set -u
hsfanim=$1 input=$2 work=$3
shift 3
command -v rsvg-convert >/dev/null || { echo "rsvg-convert not found: skipped"; exit 77; }
mkdir -p "$work" || exit 1
svg=$work/png_size.svg png=$work/png_size.png
rm -f "$svg" "$png"
"$hsfanim" plot "$input" "$@" -o "$svg" || { echo "FAIL: hsfanim plot exited $?"; exit 1; }
rsvg-convert "$svg" -o "$png" || { echo "FAIL: rsvg-convert exited $?"; exit 1; }
want_w=$(xmllint --xpath 'string(/*/@width)' "$svg")
want_h=$(xmllint --xpath 'string(/*/@height)' "$svg")
# Bytes 0-7 signature, 8-15 the IHDR length and type, 16-23 width and height (big-endian).
read -r -a b <<<"$(od -An -v -tu1 -N24 "$png" | tr -s ' \n' '  ')"
[ "${#b[@]}" -eq 24 ] || { echo "FAIL: $png has fewer than 24 bytes"; exit 1; }
[ "${b[*]:0:8}" = "137 80 78 71 13 10 26 10" ] || { echo "FAIL: $png has no PNG signature"; exit 1; }
[ "${b[*]:12:4}" = "73 72 68 82" ] || { echo "FAIL: $png does not start with IHDR"; exit 1; }
w=$(( (b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19] ))
h=$(( (b[20] << 24) | (b[21] << 16) | (b[22] << 8) | b[23] ))
[ "$w" = "$want_w" ] && [ "$h" = "$want_h" ] || { echo "FAIL: $png is ${w}x${h}, the SVG ${want_w}x${want_h}"; exit 1; }
grep -aq IDAT "$png" || { echo "FAIL: $png has no image data"; exit 1; }
size=$(wc -c <"$png")
# A blank page of this size compresses to about 1.5 kB; a drawn one to tens of kB.
[ "$size" -gt 8000 ] || { echo "FAIL: $png is only $size bytes: blank?"; exit 1; }
echo "ok: ${w}x${h}, $size bytes"
