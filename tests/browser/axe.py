"""The accessibility audit of the browser tests: axe-core (WCAG 2 A/AA rules) run inside a page.

axe-core comes from the npm registry once, at the version pinned here (the audit's rules change
between versions, so the tests are reproducible only with a fixed one), into
``tests/browser/vendor/`` (git-ignored), the way ``docs/fetch_js.py`` fetches the site's files:
``python tests/browser/axe.py`` by hand, or on first use. No page ever loads it from a CDN.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

VERSION = "4.10.3"
VENDOR = Path(__file__).resolve().parent / "vendor"
AXE_JS = VENDOR / f"axe-core-{VERSION}.min.js"
#: the rule sets of the audit (axe's tags): WCAG 2.0, 2.1 and 2.2 at levels A and AA
TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa"]
#: the impacts that fail the audit
FAILING = ("serious", "critical")


def fetch() -> Path:
    """``axe.min.js`` of axe-core ``VERSION`` (npm, once); its path."""
    if AXE_JS.is_file():
        return AXE_JS
    npm = shutil.which("npm")
    if npm is None:
        raise RuntimeError("tests/browser/axe.py: npm is not on PATH (Debian: apt-get install npm)")
    with tempfile.TemporaryDirectory(prefix="ikteach-axe-") as tmp:
        subprocess.run([npm, "install", "--no-save", "--no-package-lock", "--no-audit", "--no-fund",
                        "--ignore-scripts", "--loglevel=error", "--prefix", tmp, f"axe-core@{VERSION}"],
                       check=True, stdin=subprocess.DEVNULL)
        VENDOR.mkdir(exist_ok=True)
        src = Path(tmp) / "node_modules" / "axe-core"
        shutil.copy2(src / "axe.min.js", AXE_JS)
        shutil.copy2(src / "LICENSE", VENDOR / "axe-core.LICENSE")
    return AXE_JS


def audit(page: Any, include: str | None = None) -> list[dict[str, Any]]:
    """Run axe-core's WCAG 2 A/AA rules on ``page`` (or the part ``include`` selects): every
    violation, as ``{"id", "impact", "help", "nodes": [html, …]}``."""
    page.add_script_tag(path=str(fetch()))
    raw = page.evaluate(
        """async ([tags, include]) => {
          const r = await axe.run(include ? { include: [include] } : document,
                                  { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] });
          return r.violations.map(v => ({ id: v.id, impact: v.impact, help: v.help,
                                          nodes: v.nodes.map(n => n.html.slice(0, 160)) }));
        }""", [TAGS, include])
    return list(raw)


def failing(violations: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The violations that fail the audit (serious or critical)."""
    return [v for v in violations if v["impact"] in FAILING]


def summary(violations: list[dict[str, Any]]) -> str:
    return "; ".join(f"{v['id']} ({v['impact']}, {len(v['nodes'])}×): {v['help']} — {v['nodes'][:2]}"
                     for v in violations)


if __name__ == "__main__":
    print(fetch())
    sys.exit(0)
