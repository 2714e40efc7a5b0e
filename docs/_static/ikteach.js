/* ikteach site: two fixes on top of sphinx-book-theme.
 *
 * 1. The ☰ (site navigation) and "contents" buttons of the article header.
 *    pydata-sphinx-theme and sphinx-book-theme attach their sidebar handlers to the *first*
 *    `.primary-toggle` / `.secondary-toggle` of the page, which is the navbar's copy that
 *    sphinx-book-theme hides; the visible buttons in the article header got no handler and did
 *    nothing at any width. Each visible copy forwards its click to the first one, so the themes'
 *    own code runs: on a wide screen the sidebar collapses or comes back, on a narrow one it
 *    opens as a dialog.
 *
 * 2. Display maths wider than the column. MathJax 3 does not break lines, and the theme lets a
 *    wide formula scroll sideways (on a phone most of it is out of sight). Each display formula
 *    that does not fit is typeset smaller until it does, but not below MIN_FONT_PX (the smallest
 *    text the site shows, as in its figures); a formula wider than that still scrolls. Again
 *    whenever the window changes size.
 *
 * 3. Scrolling by keyboard. A code block or output wider than the column scrolls sideways; it
 *    gets a tab stop (tabindex 0) so that it can be scrolled with the arrow keys too (WCAG 2.1.1,
 *    axe's scrollable-region-focusable). Again whenever the window changes size.
 */
(() => {
  const MIN_FONT_PX = 10.5;

  const forwardToggles = () => {
    for (const kind of ["primary", "secondary"]) {
      const [first, ...others] = document.querySelectorAll(`.${kind}-toggle`);
      for (const button of others) {
        button.addEventListener("click", (event) => {
          event.preventDefault();
          event.stopPropagation();
          first.click();
        });
      }
    }
  };

  const fitDisplayMaths = () => {
    // display maths: a div.math block, or a $$ … $$ that myst-nb left inside a paragraph (span.math)
    for (const box of document.querySelectorAll("div.math mjx-container[display='true'], "
                                                + "span.math mjx-container[display='true']")) {
      // MathJax sets its own font-size (in %, to match the text's x-height): scale from that.
      if (box.dataset.ikteachFontSize === undefined) {
        box.dataset.ikteachFontSize = box.style.fontSize;
      }
      const base = box.dataset.ikteachFontSize;
      const basePercent = base.endsWith("%") ? parseFloat(base) : 100;
      box.style.fontSize = base;
      const scale = box.clientWidth / box.scrollWidth;
      if (scale < 1) {
        const parentPx = parseFloat(getComputedStyle(box.parentElement).fontSize) || 16;
        const percent = Math.max(100 * MIN_FONT_PX / parentPx, scale * 0.98 * basePercent);
        box.style.fontSize = `${percent.toFixed(1)}%`;
      }
    }
    document.documentElement.dataset.ikteachMathsFitted = "yes";
  };

  const whenTypeset = () => {
    const mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) {
      mj.startup.promise.then(fitDisplayMaths);
    } else if (document.querySelector("div.math, span.math")) {
      setTimeout(whenTypeset, 100);
    }
  };

  const tabScrollable = () => {
    for (const el of document.querySelectorAll("pre, div.cell_output, div.math, div.output")) {
      if (el.scrollWidth > el.clientWidth + 1 && !el.hasAttribute("tabindex")) el.setAttribute("tabindex", "0");
    }
  };

  let resizeTimer = 0;
  window.addEventListener("resize", () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => { fitDisplayMaths(); tabScrollable(); }, 100);
  });
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", () => { forwardToggles(); whenTypeset(); tabScrollable(); });
  } else {
    forwardToggles();
    whenTypeset();
    tabScrollable();
  }
  window.addEventListener("load", tabScrollable);
})();
