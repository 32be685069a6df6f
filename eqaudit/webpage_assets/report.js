// eqaudit report filters: hide the cards that do not match. Without JavaScript the form stays hidden.
(function () {
  "use strict";
  var form = document.getElementById("filters");
  var selects = Array.prototype.slice.call(form.querySelectorAll("select[data-filter]"));
  var claims = Array.prototype.slice.call(document.querySelectorAll("article.claim"));
  var findings = Array.prototype.slice.call(document.querySelectorAll("article.finding"));
  var groups = Array.prototype.slice.call(document.querySelectorAll("section.group"));
  var shown = document.getElementById("shown");
  function wanted() {
    var w = {};
    selects.forEach(function (s) { if (s.value) { w[s.dataset.filter] = s.value; } });
    return w;
  }
  function matches(el, w) {
    return Object.keys(w).every(function (k) { return el.dataset[k] === undefined || el.dataset[k] === w[k]; });
  }
  function apply() {
    var w = wanted(), n = 0;
    claims.forEach(function (c) { var ok = matches(c, w); c.hidden = !ok; if (ok) { n += 1; } });
    findings.forEach(function (f) {
      var ok = (!w.paper || f.dataset.paper === w.paper) && (!w.cause || f.dataset.cause === w.cause);
      f.hidden = !ok || !!(w.section || (w.verdict && w.verdict !== "discrepancy"));
    });
    groups.forEach(function (g) { g.hidden = !g.querySelector("article.claim:not([hidden])"); });
    shown.textContent = n + " of " + claims.length + " claims shown";
  }
  selects.forEach(function (s) { s.addEventListener("change", apply); });
  form.hidden = false;
  apply();
})();
