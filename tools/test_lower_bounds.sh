#!/usr/bin/env bash
# Test ikteach on the oldest releases its dependency ranges admit (pyproject.toml's floors) for
# the four libraries the engine is built on: numpy, scipy, matplotlib, ipywidgets (anywidget too),
# in a throw-away venv, with the library's tests (not the browser, notebook and docs tests, which
# need the lab/docs stack of today). The result is written down in docs/dependencies.md.
#
#   tools/test_lower_bounds.sh [PYTHON]        (default python3; CPython 3.11 is what was tested)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
PY=${1:-python3}
floor() {  # floor NAME: the version after "NAME>=" in pyproject.toml's dependencies
    sed -n "s/^ *\"$1>=\([0-9.]*\)\".*/\1/p" pyproject.toml | head -n 1
}
PINS=()
for name in numpy scipy matplotlib ipywidgets anywidget; do
    v=$(floor "$name")
    [ -n "$v" ] || { echo "no floor for $name in pyproject.toml" >&2; exit 2; }
    PINS+=("${name}==${v}.*")
done
echo "floors: ${PINS[*]}"
venv=$(mktemp -d)/venv
"$PY" -m venv "$venv"
# shellcheck disable=SC1091
. "$venv/bin/activate"
pip install -q --upgrade pip setuptools wheel 2>&1 | grep -v "^WARNING: Location" || true
pip install -q "${PINS[@]}" tqdm pillow pytest pytest-xdist hypothesis 2>&1 | grep -v "^WARNING: Location" || true
pip install -q --no-deps --no-build-isolation -e . 2>&1 | grep -v "^WARNING: Location" || true
pip list 2>/dev/null | grep -iE "^(numpy|scipy|matplotlib|ipywidgets|anywidget) "
TESTS=(tests/test_fk.py tests/test_jacobian.py tests/test_chain.py tests/test_kernel.py tests/test_solve.py
       tests/test_solvers.py tests/test_stopping.py tests/test_batch.py tests/test_linesearch.py
       tests/test_asf.py tests/test_amc.py tests/test_bvh.py tests/test_roundtrip.py tests/test_clip.py
       tests/test_bad_input.py tests/test_motion_ik.py tests/test_convergence.py tests/test_analysis.py
       tests/test_draw.py tests/test_widgets.py tests/test_properties.py)
MPLBACKEND=Agg python -m pytest -q -p no:cacheprovider -n 2 "${TESTS[@]}"
