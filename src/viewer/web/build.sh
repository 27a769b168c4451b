#!/usr/bin/env bash
# Builds the viewer page's script: three.js, its STL / COLLADA / OBJ loaders and OrbitControls and
# the viewer's own source (src/*.js), bundled by esbuild into one minified IIFE that the Rust writer
# (src/viewer/html.rs) inlines into every page. The output is committed, so `cargo build` needs
# neither node nor the network; run this after changing src/*.js or the pinned versions.
#
#   ./build.sh           npm ci (when node_modules is missing), build, write ../assets/
#   ./build.sh --check   build and compare with the committed ../assets/ (exit 1 when they differ)
#
# Reproducible: the options are fixed (no source map, no metafile, no timestamps, paths relative to
# this folder, which minification drops anyway), and every build runs esbuild twice and refuses to
# write when the two outputs differ.
set -euo pipefail
cd "$(dirname "$0")"

check=0
if [[ "${1:-}" == "--check" ]]; then
  check=1
fi

if [[ ! -x node_modules/.bin/esbuild ]]; then
  npm ci --no-audit --no-fund
fi

three_version=$(node -p "require('./node_modules/three/package.json').version")
esbuild_version=$(node_modules/.bin/esbuild --version)
[[ "$three_version" == "0.187.0" ]] || { echo "three $three_version installed, package.json pins 0.187.0" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

bundle() {
  node_modules/.bin/esbuild src/main.js \
    --bundle \
    --format=iife \
    --platform=browser \
    --target=es2020 \
    --minify \
    --charset=ascii \
    --legal-comments=eof \
    --log-level=warning \
    --outfile="$1"
}

bundle "$tmp/a.js"
bundle "$tmp/b.js"
cmp -s "$tmp/a.js" "$tmp/b.js" || { echo "esbuild gave two different outputs for the same input" >&2; exit 1; }

# The page inlines the script inside <script>...</script>: it must not end that element early.
if grep -qi '</script\|<!--\|<script' "$tmp/a.js"; then
  echo "the bundle contains '</script', '<script' or '<!--': it cannot be inlined" >&2
  exit 1
fi
if grep -q "$PWD" "$tmp/a.js"; then
  echo "the bundle contains this folder's absolute path" >&2
  exit 1
fi

{
  printf '/* ikpath viewer: three.js %s bundled by esbuild %s (src/viewer/web/build.sh); three.js is MIT-licensed, see THREE_LICENSE */\n' \
    "$three_version" "$esbuild_version"
  cat "$tmp/a.js"
} > "$tmp/viewer.js"
cp node_modules/three/LICENSE "$tmp/THREE_LICENSE"
printf '%s\n' "$three_version" > "$tmp/THREE_VERSION"

out=../assets
if [[ $check == 1 ]]; then
  status=0
  for f in viewer.js THREE_LICENSE THREE_VERSION; do
    if ! cmp -s "$tmp/$f" "$out/$f"; then
      echo "$out/$f differs from a fresh build: run src/viewer/web/build.sh and commit the result" >&2
      status=1
    fi
  done
  [[ $status == 0 ]] && echo "the committed bundle equals a fresh build ($(wc -c < "$tmp/viewer.js") bytes)"
  exit $status
fi

mkdir -p "$out"
for f in viewer.js THREE_LICENSE THREE_VERSION; do
  cp "$tmp/$f" "$out/$f"
done
echo "wrote $out/viewer.js ($(wc -c < "$out/viewer.js") bytes, three $three_version, esbuild $esbuild_version)"
