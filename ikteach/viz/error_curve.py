"""The error curve of the reach panel: ``|e_k|`` against iteration ``k`` as a small SVG.

Drawn as text (well under 1 ms): a matplotlib 2D axes with log ticks costs 15-40 ms a redraw, more
than the whole skeleton. Plain ASCII labels, decade ticks ``1e-3``, the tolerance dashed.
"""

from __future__ import annotations

import html

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["error_curve_svg"]


def error_curve_svg(errors: ArrayLike, tol: float | None = None, unit: str = "m", *, marker: int | None = None,
                    width: int = 330, height: int = 200, title: str = "error of the last solve") -> str:
    """``|e_k|`` against iteration ``k`` on a log axis, as a small self-contained SVG (plain ASCII labels).

    ``marker``: the iteration to mark (default the last). Decade ticks are labelled ``1e-3``.
    """
    e = np.maximum(np.asarray(errors, dtype=float).reshape(-1), 1e-16)
    e = e[np.isfinite(e)] if len(e) else e
    L, R, T, B = 52, 10, 22, 34
    pw, ph = width - L - R, height - T - B
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'viewBox="0 0 {width} {height}" style="max-width:100%;height:auto" '
           'font-family="sans-serif" font-size="10" role="img" '
           'aria-label="error of the last solve against the iteration, log scale">',
           f'<text x="{L + pw / 2:.1f}" y="14" text-anchor="middle" font-size="11">{html.escape(title)}</text>',
           f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="white" stroke="#444" stroke-width="0.8"/>']
    ylab = html.escape(f"error |t - x| ({unit})")
    out.append(f'<text transform="translate(12,{T + ph / 2:.1f}) rotate(-90)" text-anchor="middle">{ylab}</text>')
    out.append(f'<text x="{L + pw / 2:.1f}" y="{height - 4}" text-anchor="middle">iteration k</text>')
    if len(e) == 0:
        out.append(f'<text x="{L + pw / 2:.1f}" y="{T + ph / 2:.1f}" text-anchor="middle" fill="#595959">'
                   "no solve yet</text></svg>")
        return "".join(out)
    vals = np.append(e, tol) if tol else e
    d0 = int(np.floor(np.log10(vals.min()))) - (1 if tol else 0)
    d1 = max(int(np.ceil(np.log10(vals.max()))), d0 + 1)
    n = max(len(e) - 1, 1)

    def px(k: float) -> float:
        return L + pw * k / n

    def py(v: float) -> float:
        return float(T + ph * (d1 - np.log10(v)) / (d1 - d0))

    stride = max(1, int(np.ceil((d1 - d0) / 5)))
    for d in range(d0, d1 + 1, stride):
        y = py(10.0**d)
        out.append(f'<line x1="{L}" x2="{L + pw}" y1="{y:.1f}" y2="{y:.1f}" stroke="#e3e3e3"/>')
        out.append(f'<text x="{L - 4}" y="{y + 3:.1f}" text-anchor="end">1e{d}</text>')
    xt = np.unique(np.round(np.linspace(0, n, min(n, 5) + 1)).astype(int))
    for k in xt:
        out.append(f'<text x="{px(k):.1f}" y="{T + ph + 13}" text-anchor="middle">{k}</text>')
    if tol:
        y = py(tol)
        out.append(f'<line x1="{L}" x2="{L + pw}" y1="{y:.1f}" y2="{y:.1f}" stroke="#666" stroke-dasharray="3,3"/>')
        out.append(f'<text x="{L + pw - 3}" y="{y - 3:.1f}" text-anchor="end" fill="#595959">tol</text>')
    if len(e) > 1:
        pts = " ".join(f"{px(k):.1f},{py(v):.1f}" for k, v in enumerate(e))
    else:
        pts = f"{px(0):.1f},{py(e[0]):.1f} {px(n):.1f},{py(e[0]):.1f}"
    out.append(f'<polyline points="{pts}" fill="none" stroke="#1f77b4" stroke-width="1.6"/>')
    km = len(e) - 1 if marker is None else int(min(max(marker, 0), len(e) - 1))
    out.append(f'<circle cx="{px(km):.1f}" cy="{py(e[km]):.1f}" r="3.5" fill="#d62728"/>')
    out.append(f'<text x="{L + 4}" y="{T + 12}" fill="#1f77b4">|e_k|</text>')
    out.append("</svg>")
    return "".join(out)
