#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# FBX export size next to the GLB export of the same clips, for every take in tests/data:
# each take is exported twice with mocapcut-cli (one file per take, the clips the detector
# finds), as GLB and as FBX, and the table gives frames, joints, both sizes and their ratio.
#
#   scripts/fbx-size-table.sh [BUILD_DIR]     (default ./build; needs mocapcut-cli built)
set -e
cd "$(dirname "$0")/.."
CLI="${1:-build}/app/mocapcut-cli"
[ -x "$CLI" ] || { echo "no $CLI: build the mocapcut-cli target first" >&2; exit 1; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
printf '%-58s %6s %6s %10s %10s %6s\n' take frames joints glb fbx ratio
find tests/data -type f \( -name '*.bvh' -o -name '*.amc' -o -name '*.fbx' -o -name '*.glb' -o -name '*.gltf' -o -name '*.dae' \) \
    -not -path 'tests/data/broken/*' | LC_ALL=C sort | while read -r take; do
  rm -rf "$TMP/glb" "$TMP/fbx"
  if ! "$CLI" export "$take" --out "$TMP/glb" --format glb --one-file >/dev/null 2>&1 \
     || ! "$CLI" export "$take" --out "$TMP/fbx" --format fbx --one-file >/dev/null 2>&1; then
    printf '%-58s (not exported)\n' "${take#tests/data/}"
    continue
  fi
  glb=$(cat "$TMP"/glb/*.glb | wc -c)
  fbx=$(cat "$TMP"/fbx/*.fbx | wc -c)
  info=$("$CLI" info "$take" 2>/dev/null || true)
  frames=$(printf '%s' "$info" | python3 -c 'import json,sys; print(json.load(sys.stdin)["frames"])' 2>/dev/null || echo '?')
  joints=$(printf '%s' "$info" | python3 -c 'import json,sys; print(len(json.load(sys.stdin)["joints"]))' 2>/dev/null || echo '?')
  printf '%-58s %6s %6s %10d %10d %6.3f\n' "${take#tests/data/}" "$frames" "$joints" "$glb" "$fbx" "$(awk "BEGIN { print $fbx / $glb }")"
done
