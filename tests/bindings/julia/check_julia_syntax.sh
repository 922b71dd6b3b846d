#!/bin/sh
# SPDX-License-Identifier: MIT
# CTest julia_syntax: capi/julia/RCPack.jl parses with the tree-sitter Julia
# grammar (Julia itself cannot be installed here). The set-up installs the
# npm packages tree-sitter-julia (which ships the grammar as WebAssembly) and
# web-tree-sitter into WORKDIR; where node or the npm registry is not
# reachable the test says so and is skipped. A copy of the module with one
# `end` removed must fail, so the check can fail.
# Usage: check_julia_syntax.sh RCPack.jl WORKDIR
set -u
jl=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || { echo "skipped: node and npm are needed"; exit 0; }
mkdir -p "$work"
if [ ! -f "$work/node_modules/tree-sitter-julia/tree-sitter-julia.wasm" ]; then
  (cd "$work" && timeout 300 npm install --no-audit --no-fund --ignore-scripts --no-save \
     tree-sitter-julia@0.23.1 web-tree-sitter@0.25.3 >npm.log 2>&1) ||
    { echo "skipped: npm install failed (registry unreachable?):"; tail -3 "$work/npm.log"; exit 0; }
fi
node "$here/parse_julia.cjs" "$work/node_modules" "$jl" || exit 1
# The check itself: a module with a syntax error is refused.
awk 'BEGIN{done=0} /^end$/ && !done {done=1; next} {print}' "$jl" >"$work/broken.jl"
if node "$here/parse_julia.cjs" "$work/node_modules" "$work/broken.jl" >"$work/broken.log" 2>&1; then
  echo "FAILED: a module with a missing 'end' parsed without error" >&2
  exit 1
fi
echo "julia_syntax: RCPack.jl parses; a broken copy does not ($(tail -1 "$work/broken.log"))"
