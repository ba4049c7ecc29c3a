#!/usr/bin/env bash
# Runs every ```python block of docs/python.md, in order, as one script in a
# fresh temporary folder (as a notebook's cells run in one kernel): a cell
# of the walk-through that fails fails this test.
# Usage: run_python_doc.sh DOC.md PYTHON
set -euo pipefail
doc=$1
python=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
awk '/^```python$/ {on = 1; next} /^```$/ {on = 0; next} on' "$doc" > "$work/doc.py"
echo "python doc: $(grep -c '^```python$' "$doc") python blocks, $(grep -c . "$work/doc.py") lines"
cd "$work"
"$python" "$work/doc.py"
echo "python doc: every cell ran"
