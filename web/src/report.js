// cdprsim HTML report (docs/report-format.md). Placeholder until the report front end lands.
(function () {
  "use strict";
  const data = JSON.parse(document.getElementById("cdpr-data").textContent);
  document.getElementById("cdpr-app").textContent = data.title;
  window.cdprReport = { ready: true, kind: data.kind, plots: 0, animations: 0 };
})();
