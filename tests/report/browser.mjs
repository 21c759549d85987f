// What the browser tests of the HTML reports share (report_test.mjs, workspace_test.mjs):
// Chromium's flags, playwright-core from web/node_modules, the no-network watch of a page.
import path from "node:path";
import { fileURLToPath } from "node:url";
import { createRequire } from "node:module";

// Chromium flags that keep it from reaching for the network on this closed machine.
export const CHROMIUM_ARGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];

// playwright-core lives in web/node_modules (a devDependency of web/package.json), which is
// not on Node's module path when the script runs from the repository root. Returns null with
// the reason when it cannot be loaded.
export function loadPlaywright(nodeModules) {
  const here = path.dirname(fileURLToPath(import.meta.url));
  const dir = nodeModules ?? path.resolve(here, "../../web/node_modules");
  const require = createRequire(path.join(dir, "noop.js"));
  try {
    return { playwright: require("playwright-core") };
  } catch (e) {
    return { error: "cannot load playwright-core from " + dir + " (run npm ci in web/, or pass " +
                    "--node-modules): " + e.message };
  }
}

// Addresses in the file text other than XML namespace identifiers (www.w3.org), also when
// written with JSON-escaped slashes (https:\/\/...).
export function foreignAddresses(text) {
  const found = text.match(/https?:(\\?\/){2}[^\s"'<>)]*/g) ?? [];
  return found.filter((u) => !/^https?:(\\?\/){2}www\.w3\.org\\?\//.test(u));
}

// Screenshot name: the folder and the file name, since the cli writes every report as
// RESULTS/report.html (cmp/report.html -> cmp_report-compare.png).
export function shotName(file) {
  const abs = path.resolve(file);
  return `${path.basename(path.dirname(abs))}_${path.basename(abs, ".html")}`;
}

// Collects the page's console errors and page errors, and aborts and counts every request
// that is not the file itself or inline data.
export async function watchPage(page) {
  const consoleErrors = [];
  const blocked = [];
  page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
  page.on("pageerror", (e) => consoleErrors.push("pageerror: " + e.message));
  await page.route("**/*", (route) => {
    const url = route.request().url();
    if (/^(file|data|blob):/.test(url)) return route.continue();
    blocked.push(url);
    return route.abort();
  });
  return { consoleErrors, blocked };
}
