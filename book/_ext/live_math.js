/* The book's mathematics, where it must be typeset in the page (book/_ext/typeset.py).

   Written into _static/chain3dof-math.js by the build, which puts the page's MathJax
   configuration in place of __MATHJAX_CONFIG__.

   1. window.chain3dofTypeset(element) -> Promise.  The book's own equations come typeset
      from the build; what appears later (an exercise's "read as" preview, its feedback)
      is typeset here.  The first call loads MathJax from the site's copy
      (_static/mathjax/tex-chtml.js, beside this file), configured as the build's MathJax
      was, with no typesetting of its own at start-up; every call then typesets just
      `element`, one call after another.  The promise is rejected if MathJax cannot load.
   2. The search page's snippets: Sphinx's searchtools.js shows the text of the fetched
      page around a hit, where a formula (an image) would be missing; here each formula is
      put back as its line of text, the image's alt text ("K₂ = (1/2) m₂ ℓ₂² θ̇₂²"). */
(function () {
  "use strict";

  var CONFIG = __MATHJAX_CONFIG__;
  var here = document.currentScript ? document.currentScript.src : document.baseURI;
  var loading = null, queue = Promise.resolve();

  function load() {
    if (loading) return loading;
    loading = new Promise(function (resolve, reject) {
      var config = JSON.parse(JSON.stringify(CONFIG));
      config.startup = Object.assign({}, config.startup, { typeset: false });
      window.MathJax = config;
      var script = document.createElement("script");
      script.src = new URL("mathjax/tex-chtml.js", here).href;
      script.async = true;
      script.onload = function () { window.MathJax.startup.promise.then(resolve, reject); };
      script.onerror = function () {
        loading = null;
        reject(new Error("MathJax did not load from " + script.src));
      };
      document.head.appendChild(script);
    });
    return loading;
  }

  window.chain3dofTypeset = function (element) {
    var done = queue.then(load).then(function () {
      window.MathJax.typesetClear([element]);
      return window.MathJax.typesetPromise([element]);
    });
    queue = done.catch(function () {});
    return done;
  };

  function readableSnippets() {
    if (typeof Search === "undefined" || !Search.htmlToText || Search.htmlToText.formulas) return;
    var original = Search.htmlToText;
    Search.htmlToText = function (htmlString, anchor) {
      var page = new DOMParser().parseFromString(htmlString, "text/html");
      page.querySelectorAll("img.c3-math").forEach(function (image) {
        image.replaceWith(page.createTextNode(image.alt));
      });
      return original.call(this, page.documentElement.outerHTML, anchor);
    };
    Search.htmlToText.formulas = true;
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", readableSnippets);
  else readableSnippets();
})();
