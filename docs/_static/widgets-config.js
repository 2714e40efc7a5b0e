// The saved widgets of a page are rendered by @jupyter-widgets/html-manager, served from this site
// (docs/fetch_js.py puts it into _static/vendor/). Tell it and RequireJS where its own files (the
// icon fonts) are: next to this script, whatever the page's folder.
(function () {
  var here = document.currentScript.src.replace(/[^/]*$/, "");
  window.__jupyter_widgets_assets_path__ = here + "vendor/html-manager/";
  if (window.require && window.require.config) {
    // (the manager derives its files' folder from these AMD modules' URLs)
    window.require.config({ paths: {
      "@jupyter-widgets/html-manager/dist": here + "vendor/html-manager",
      "@jupyter-widgets/html-manager": here + "vendor/html-manager/embed-amd"
    } });
  }
})();
