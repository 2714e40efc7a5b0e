// Accessible names for the panel's ipywidgets controls, set in the page (ipywidgets 8 leaves the
// slider handles, the play buttons and some inputs without one): WCAG 2 4.1.2 "name, role, value".

function labelOf(w) {
  const l = w.querySelector(":scope > .widget-label, :scope > label");
  return l ? l.textContent.trim() : "";
}

// Name every slider handle after its widget's label, the play widget's icon buttons after what
// they do, and text boxes and selects after their label; the readout is announced when it changes.
export function nameControls(panel) {
  for (const w of panel.querySelectorAll(".widget-slider, .jupyter-widget-slider")) {
    const name = labelOf(w);
    for (const h of w.querySelectorAll("[role=slider], .noUi-handle")) {
      if (name && !h.getAttribute("aria-label")) h.setAttribute("aria-label", name);
    }
    const ro = w.querySelector(".widget-readout");
    if (ro && name && !ro.getAttribute("aria-label")) ro.setAttribute("aria-label", `${name} value`);
  }
  const PLAY = { "fa-play": "play the iterations", "fa-pause": "pause", "fa-stop": "stop",
                  "fa-retweet": "repeat the iterations (on or off)" };
  for (const w of panel.querySelectorAll(".widget-play, .jupyter-widget-play")) {
    for (const b of w.querySelectorAll("button")) {
      const icon = b.querySelector("i");
      const what = icon && Object.keys(PLAY).find((c) => icon.classList.contains(c));
      if (!b.textContent.trim() && !b.getAttribute("aria-label")) b.setAttribute("aria-label", what ? PLAY[what] : "iterations");
    }
  }
  for (const w of panel.querySelectorAll(".widget-inline-hbox, .widget-text, .widget-dropdown, .widget-checkbox")) {
    const name = labelOf(w) || (w.querySelector("label") ? w.querySelector("label").textContent.trim() : "");
    for (const f of w.querySelectorAll("input, select")) {
      if (name && !f.getAttribute("aria-label") && !(f.id && panel.querySelector(`label[for="${f.id}"]`)?.textContent.trim())) {
        f.setAttribute("aria-label", name);
      }
    }
  }
  for (const b of panel.querySelectorAll("button")) {
    if (!b.textContent.trim() && !b.getAttribute("aria-label") && b.title) b.setAttribute("aria-label", b.title);
  }
  const ro = panel.querySelector(".ikteach-readout");
  if (ro && ro.getAttribute("aria-live") !== "polite") {
    ro.setAttribute("aria-live", "polite");
    ro.setAttribute("role", "status");
  }
  const msg = panel.querySelector(".ikteach-message");
  if (msg && msg.getAttribute("aria-live") !== "assertive") msg.setAttribute("aria-live", "assertive");
}

// Can a DOM change have brought a control to name? Not a change inside the view, an HTML widget
// (the readout, the curve, the messages) or a slider's readout: those are rewritten while a
// target is dragged, and naming the whole panel again each time would cost every frame.
const REWRITTEN = ".ikteach-view, .widget-html, .jupyter-widget-html, .widget-htmlmath, .widget-readout";
function mayAddControls(rec) {
  const t = rec.target;
  return !(t && t.closest && t.closest(REWRITTEN));
}

// Keep naming the controls while the panel's widgets render (they appear one by one).
export function watchPanel(el) {
  let panel = null, timer = 0;
  const run = () => { timer = 0; panel = panel || el.closest(".ikteach-reach-panel"); if (panel) nameControls(panel); };
  const mo = new MutationObserver((recs) => { if (!timer && recs.some(mayAddControls)) timer = setTimeout(run, 50); });
  const start = () => {
    panel = el.closest(".ikteach-reach-panel");
    mo.observe(panel || document.body, { childList: true, subtree: true });
    run();
  };
  setTimeout(start, 0);
  return () => mo.disconnect();
}
