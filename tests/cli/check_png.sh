#!/usr/bin/env bash
# check_png.sh DIR MIN_COUNT FILE...: DIR holds at least MIN_COUNT PNG files, each named FILE is
# among them, and every one starts with the PNG signature and is of plausible size (> 5 kB).
set -u
dir=$1 min=$2
shift 2
failed=0
count=$(find "$dir" -maxdepth 1 -name '*.png' | wc -l)
[ "$count" -ge "$min" ] || { echo "check_png.sh: $count PNG files in $dir, expected >= $min" >&2; failed=1; }
for f in "$@"; do
  [ -s "$dir/$f" ] || { echo "check_png.sh: $dir/$f is missing" >&2; failed=1; }
done
for f in "$dir"/*.png; do
  [ -e "$f" ] || continue
  sig=$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')
  [ "$sig" = "89504e470d0a1a0a" ] || { echo "check_png.sh: $f has no PNG signature" >&2; failed=1; }
  size=$(stat -c %s "$f")
  [ "$size" -gt 5000 ] || { echo "check_png.sh: $f is only $size bytes" >&2; failed=1; }
done
exit $failed
