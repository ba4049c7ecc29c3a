#!/usr/bin/env bash
# Runs every ```sh block of docs/tutorial.md, in order, in one bash shell
# with -e, in a fresh temporary folder, with the built vppsim first on PATH:
# a command of the tutorial that fails fails this test.
# Usage: run_tutorial.sh TUTORIAL.md VPPSIM_BINARY
set -euo pipefail
tutorial=$1
binary=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin"
ln -s "$(realpath "$binary")" "$work/bin/vppsim"
awk '/^```sh$/ {on = 1; next} /^```$/ {on = 0; next} on' "$tutorial" > "$work/tutorial.sh"
blocks=$(grep -c '^```sh$' "$tutorial")
echo "tutorial: $blocks shell blocks, $(grep -c . "$work/tutorial.sh") lines"
cd "$work"
PATH="$work/bin:$PATH" bash -euo pipefail -x "$work/tutorial.sh"
echo "tutorial: every command ran"
