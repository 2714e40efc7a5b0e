#!/usr/bin/env bash
# Move the lock forward and say what broke: re-resolve requirements/ci.txt with every package at
# its newest allowed release, show which pins moved, then run .ci/run (fresh venv, the lock, ruff,
# mypy, the docs, the whole suite) on the new lock. Exit status: that of .ci/run. On a failure the
# new lock stays in the work tree for you to fix the code against (or `git checkout
# requirements/ci.txt` to go back); nothing is committed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
old=$(mktemp)
cp requirements/ci.txt "$old"
tools/lock.sh --upgrade
echo "=== pins that moved"
diff <(grep -E '^[A-Za-z0-9]' "$old" | sed 's/ .*//') <(grep -E '^[A-Za-z0-9]' requirements/ci.txt | sed 's/ .*//') \
    | grep -E '^[<>]' || echo "  (none)"
rm -f "$old"
echo "=== .ci/run on the new lock"
rc=0
bash .ci/run 2>&1 | tee .ci/refresh.log || rc=$?
if [ "$rc" -ne 0 ]; then
    echo "=== what broke (from .ci/refresh.log)"
    grep -E '^(FAILED|ERROR)|error:|Error' .ci/refresh.log | head -40 || true
fi
exit "$rc"
