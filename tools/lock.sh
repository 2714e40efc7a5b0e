#!/usr/bin/env bash
# Regenerate requirements/ci.txt, the lock of everything .ci/run installs (runtime, test, docs, lint
# and type tools, the build backend), exact versions with hashes, for CPython 3.11 on Linux (CI's
# Python), and requirements/uv.txt, the pinned installer that installs it. pyproject.toml keeps
# ranges (ikteach is a library); these files pin what CI proves.
#
#   tools/lock.sh              re-resolve, keeping the current pins where they still satisfy pyproject
#   tools/lock.sh --upgrade    move every pin to the newest release the ranges allow
#
# tools/refresh_lock.sh does the --upgrade and runs the whole suite on the result.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
UV=(uv)
command -v uv >/dev/null 2>&1 || { python3 -m uv --version >/dev/null 2>&1 || python3 -m pip install -q uv; UV=(python3 -m uv); }
"${UV[@]}" pip compile pyproject.toml requirements/build.in --extra test --extra docs \
    --generate-hashes --python-version 3.11 --quiet "$@" -o requirements/ci.txt
"${UV[@]}" pip compile requirements/uv.in --generate-hashes --python-version 3.11 --quiet "$@" -o requirements/uv.txt
echo "requirements/ci.txt: $(grep -cE '^[A-Za-z0-9]' requirements/ci.txt) packages pinned"
