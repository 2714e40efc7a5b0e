#!/usr/bin/env bash
# Mutation testing of the stop rules (issue 17, item 5): mutmut mutates ikteach/ik/stopping.py,
# ikteach/ik/rules.py and ikteach/ik/problem.py one change at a time ([tool.mutmut] in
# pyproject.toml: the files, the test selection, the work folder /tmp/ikteach-mutants) and runs
# the tests that cover each changed function; a mutant is killed when a test fails.
#
#     tools/mutation.sh            # PYTHON=... to choose the interpreter, JOBS=2 processes
#
# Needs the `mutation` extra (pip install -e ".[test,mutation]"). Prints every surviving mutant
# and the score; docs/mutation.md lists the survivors of the last run and why each is harmless.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python}
rm -rf /tmp/ikteach-mutants
"$PY" -m mutmut run --max-children "${JOBS:-2}" >/tmp/ikteach-mutation-run.log 2>&1 || true
"$PY" -m mutmut results --all true >/tmp/ikteach-mutation-results.txt
"$PY" - <<'PY'
import collections, re
rows = [ln.strip() for ln in open("/tmp/ikteach-mutation-results.txt") if ":" in ln]
status = collections.Counter(ln.rsplit(":", 1)[1].strip() for ln in rows)
for ln in rows:
    if not ln.endswith(("killed", "timeout", "segfault")):
        print(ln)
total = sum(status.values())
killed = status["killed"] + status["timeout"] + status["segfault"]
print(dict(status))
print(f"mutation score: {killed}/{total} = {100 * killed / max(total, 1):.1f} % killed")
PY
