// What the panel shows of a solve, written in the page: the readout, the messages, the error
// curve. The same text as the kernel writes (ikteach/viz/widgets.py, reach_state.fmt_number,
// error_curve.error_curve_svg), so a page and a kernel showing the same solve show the same
// numbers.

// A number as Python's `fmt_number` writes it: `12`, `0.0008123`, `-1.5e-07` ("{:.4g}", no U+2212).
export function fmtNumber(v) {
  if (!Number.isFinite(v)) return Number.isNaN(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v === Math.trunc(v) && Math.abs(v) < 1e15) return String(v);
  const [mant, ex] = v.toExponential(3).split("e");
  const exp = parseInt(ex, 10);
  const strip = (s) => (s.includes(".") ? s.replace(/0+$/, "").replace(/\.$/, "") : s);
  if (exp >= -4 && exp < 4) return strip(v.toFixed(3 - exp));
  return `${strip(mant)}e${exp < 0 ? "-" : "+"}${String(Math.abs(exp)).padStart(2, "0")}`;
}

const esc = (s) => String(s).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");

// The readout widget's HTML: `iterations: … | error: … | reason: … | method: … | time: …`, each
// value in a span of class `ikteach-<name>` (what the tests and the kernel read).
export function readoutHtml(parts, note) {
  if (!parts.length) {
    return `<span class="ikteach-readout-text">${esc(note || "move the target (sliders or the red ball) or press solve")}</span>`;
  }
  const spans = parts.map(([k, v]) => `${k}: <span class="ikteach-${k}">${esc(v)}</span>`).join(" | ");
  return `<span class="ikteach-readout-text">${spans}${note ? " | " + esc(note) : ""}</span>`;
}

export function readoutText(parts, note) {
  return parts.map(([k, v]) => `${k}: ${v}`).join(" | ") + (note ? ` | ${note}` : "");
}

export function messagesHtml(msgs) {
  const items = Object.values(msgs).map((m) => `<div>${esc(m)}</div>`).join("");
  return items ? `<div style="color:#b00020">${items}</div>` : "";
}

// |e_k| against iteration k on a log axis (error_curve_svg in Python, drawn the same way).
export function errorCurveSvg(errors, tol, unit, marker = null, width = 330, height = 200) {
  const e = Array.from(errors, (v) => Math.max(v, 1e-16)).filter((v) => Number.isFinite(v));
  const L = 52, R = 10, T = 22, B = 34, pw = width - L - R, ph = height - T - B;
  const f1 = (v) => v.toFixed(1);
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" ` +
    `style="max-width:100%;height:auto" font-family="sans-serif" font-size="10" role="img" ` +
    `aria-label="error of the last solve against the iteration, log scale">`,
  `<text x="${f1(L + pw / 2)}" y="14" text-anchor="middle" font-size="11">error of the last solve</text>`,
  `<rect x="${L}" y="${T}" width="${pw}" height="${ph}" fill="white" stroke="#444" stroke-width="0.8"/>`,
  `<text transform="translate(12,${f1(T + ph / 2)}) rotate(-90)" text-anchor="middle">${esc(`error |t - x| (${unit})`)}</text>`,
  `<text x="${f1(L + pw / 2)}" y="${height - 4}" text-anchor="middle">iteration k</text>`];
  if (!e.length) {
    out.push(`<text x="${f1(L + pw / 2)}" y="${f1(T + ph / 2)}" text-anchor="middle" fill="#595959">no solve yet</text></svg>`);
    return out.join("");
  }
  const vals = tol ? [...e, tol] : e;
  const d0 = Math.floor(Math.log10(Math.min(...vals))) - (tol ? 1 : 0);
  const d1 = Math.max(Math.ceil(Math.log10(Math.max(...vals))), d0 + 1);
  const n = Math.max(e.length - 1, 1);
  const px = (k) => L + pw * k / n, py = (v) => T + ph * (d1 - Math.log10(v)) / (d1 - d0);
  const stride = Math.max(1, Math.ceil((d1 - d0) / 5));
  for (let d = d0; d <= d1; d += stride) {
    const y = py(10 ** d);
    out.push(`<line x1="${L}" x2="${L + pw}" y1="${f1(y)}" y2="${f1(y)}" stroke="#e3e3e3"/>`);
    out.push(`<text x="${L - 4}" y="${f1(y + 3)}" text-anchor="end">1e${d}</text>`);
  }
  const xt = new Set();
  const m = Math.min(n, 5);
  for (let i = 0; i <= m; i++) xt.add(Math.round(n * i / m));
  for (const k of xt) out.push(`<text x="${f1(px(k))}" y="${T + ph + 13}" text-anchor="middle">${k}</text>`);
  if (tol) {
    const y = py(tol);
    out.push(`<line x1="${L}" x2="${L + pw}" y1="${f1(y)}" y2="${f1(y)}" stroke="#666" stroke-dasharray="3,3"/>`);
    out.push(`<text x="${L + pw - 3}" y="${f1(y - 3)}" text-anchor="end" fill="#595959">tol</text>`);
  }
  const pts = e.length > 1 ? e.map((v, k) => `${f1(px(k))},${f1(py(v))}`).join(" ")
    : `${f1(px(0))},${f1(py(e[0]))} ${f1(px(n))},${f1(py(e[0]))}`;
  out.push(`<polyline points="${pts}" fill="none" stroke="#1f77b4" stroke-width="1.6"/>`);
  const km = marker === null ? e.length - 1 : Math.min(Math.max(marker, 0), e.length - 1);
  out.push(`<circle cx="${f1(px(km))}" cy="${f1(py(e[km]))}" r="3.5" fill="#d62728"/>`);
  out.push(`<text x="${L + 4}" y="${T + 12}" fill="#1f77b4">|e_k|</text>`);
  out.push("</svg>");
  return out.join("");
}
