// The saved widgets of a page are rendered by @jupyter-widgets/html-manager, served from this site
// (docs/fetch_js.py puts it into _static/vendor/). Tell it and RequireJS where its own files (the
// icon fonts) are: next to this script, whatever the page's folder.
(function () {
  var here = document.currentScript.src.replace(/[^/]*$/, "");
  window.__jupyter_widgets_assets_path__ = here + "vendor/html-manager/";
  // the reach panel's view imports its bundle (three.js + ik.js) from here: one file for the site
  window.__ikteach_static__ = here;
  if (window.require && window.require.config) {
    // (the manager derives its files' folder from these AMD modules' URLs)
    window.require.config({ paths: {
      "@jupyter-widgets/html-manager/dist": here + "vendor/html-manager",
      "@jupyter-widgets/html-manager": here + "vendor/html-manager/embed-amd",
      // the reach panel's 3D view is an anywidget: its AMD module, served by the site (no CDN)
      "anywidget": here + "vendor/anywidget/index"
    } });
  }
})();

// The widgets typeset their labels with MathJax 2's `MathJax.Hub.Queue(["Typeset", Hub, el])`;
// the site runs MathJax 3. Give them that one call, mapped onto MathJax 3's typesetPromise.
(function () {
  function shim() {
    var MJ = window.MathJax;
    if (!MJ || MJ.Hub) return;
    MJ.Hub = {
      Queue: function () {
        for (var i = 0; i < arguments.length; i++) {
          var job = arguments[i];
          if (!Array.isArray(job) || job[0] !== "Typeset") continue;
          var el = job[2] ? [job[2]] : undefined;
          var ready = MJ.startup && MJ.startup.promise ? MJ.startup.promise : Promise.resolve();
          ready.then(function () { return MJ.typesetPromise ? MJ.typesetPromise(el) : null; })
               .catch(function (err) { console.warn("MathJax typeset of a widget label failed:", err); });
        }
      }
    };
  }
  shim();
  document.addEventListener("DOMContentLoaded", shim);
})();
