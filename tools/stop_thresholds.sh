#!/usr/bin/env bash
# Each stop threshold of ikteach.solve changed by a factor of 2 (up and down), one at a time, in
# a copy of the repository: tests/test_stop_rules.py must fail for every one (issue 17, item 5).
#     tools/stop_thresholds.sh        # PYTHON=... to choose the interpreter; prints one line each
set -uo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python}
SRC=$PWD
WORK=$(mktemp -d /tmp/ikteach-thresholds.XXXXXX)
muts=(  # file # text # replacement (sed, '#' as separator)
 "ikteach/ik/solve.py#tol: float = 1e-3#tol: float = 2e-3" "ikteach/ik/solve.py#tol: float = 1e-3#tol: float = 5e-4"
 "ikteach/ik/solve.py#max_iter: int = 200#max_iter: int = 400" "ikteach/ik/solve.py#max_iter: int = 200#max_iter: int = 100"
 "ikteach/ik/solve.py#stall_tol: float = 1e-12#stall_tol: float = 2e-12"
 "ikteach/ik/solve.py#stall_tol: float = 1e-12#stall_tol: float = 5e-13"
 "ikteach/ik/solve.py#patience: int | None = 20#patience: int | None = 40"
 "ikteach/ik/solve.py#patience: int | None = 20#patience: int | None = 10"
 "ikteach/ik/solve.py#window: int = 10#window: int = 20" "ikteach/ik/solve.py#window: int = 10#window: int = 5"
 "ikteach/ik/solve.py#progress_tol: float = 1e-4#progress_tol: float = 2e-4"
 "ikteach/ik/solve.py#progress_tol: float = 1e-4#progress_tol: float = 5e-5"
 "ikteach/ik/stopping.py#LIMIT_EPS = 1e-12#LIMIT_EPS = 2e-12" "ikteach/ik/stopping.py#LIMIT_EPS = 1e-12#LIMIT_EPS = 5e-13"
 "ikteach/ik/stopping.py#BEST_REL, BEST_ABS = 1e-9, 1e-15#BEST_REL, BEST_ABS = 2e-9, 1e-15"
 "ikteach/ik/stopping.py#BEST_REL, BEST_ABS = 1e-9, 1e-15#BEST_REL, BEST_ABS = 5e-10, 1e-15"
 "ikteach/ik/stopping.py#BEST_REL, BEST_ABS = 1e-9, 1e-15#BEST_REL, BEST_ABS = 1e-9, 2e-15"
 "ikteach/ik/stopping.py#BEST_REL, BEST_ABS = 1e-9, 1e-15#BEST_REL, BEST_ABS = 1e-9, 5e-16"
 "ikteach/ik/stopping.py#STILL_CAP = 1e6#STILL_CAP = 2e6" "ikteach/ik/stopping.py#STILL_CAP = 1e6#STILL_CAP = 5e5"
 "ikteach/ik/problem.py#ch.reach \* 1e-9#ch.reach * 2e-9" "ikteach/ik/problem.py#ch.reach \* 1e-9#ch.reach * 5e-10"
 "ikteach/ik/rules.py#cond(A) > 1e12#cond(A) > 2e12" "ikteach/ik/rules.py#cond(A) > 1e12#cond(A) > 5e11"
)
caught=0
for m in "${muts[@]}"; do
  IFS='#' read -r f a b <<< "$m"
  rm -rf "$WORK/tree" && mkdir -p "$WORK/tree"
  git ls-files -z ikteach tests pyproject.toml | xargs -0 cp -a --parents -t "$WORK/tree"
  sed -i "s#$a#$b#" "$WORK/tree/$f"
  if cmp -s "$SRC/$f" "$WORK/tree/$f"; then echo "NOT APPLIED (the code moved?): $f: $a"; continue; fi
  (cd "$WORK/tree" && PYTHONPATH="$WORK/tree" "$PY" -m pytest -x -q -n0 -p no:warnings -p no:cacheprovider \
      tests/test_stop_rules.py >"$WORK/out.txt" 2>&1)
  if [ $? -ne 0 ]; then caught=$((caught + 1)); verdict="caught by $(grep -m1 '^FAILED' "$WORK/out.txt" | cut -c8-)"
  else verdict="NOT CAUGHT"; fi
  echo "$f: $a -> $b: $verdict"
done
echo "$caught of ${#muts[@]} changes caught"
rm -rf "$WORK"
