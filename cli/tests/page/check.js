// Opens the report's index.html in headless Chromium (Debian's package, driven by
// playwright-core; it never downloads a browser) and prints what the page test asserts,
// as JSON: console errors, requests beyond the page, each figure's rendered size, the
// formulas' boxes, and the playback arm before and after a scripted slider input.
// Usage: node check.js PLAYWRIGHT_CORE_DIR CHROMIUM INDEX_HTML SCREENSHOT_DIR
"use strict";
const [playwrightDir, chromium, index, shots] = process.argv.slice(2);
const { chromium: launcher } = require(playwrightDir);
const fs = require("fs");
const os = require("os");
const path = require("path");
const { pathToFileURL } = require("url");

(async () => {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "swingarm-page-"));
  // A fresh profile folder: playwright passes it as --user-data-dir.
  const browser = await launcher.launchPersistentContext(profile, {
    executablePath: chromium,
    headless: true,
    viewport: { width: 1280, height: 900 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  try {
    const page = browser.pages()[0] || await browser.newPage();
    const errors = [];
    const requests = [];
    page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
    page.on("pageerror", (e) => errors.push(String(e)));
    const url = pathToFileURL(index).href;
    page.on("request", (r) => { if (r.url() !== url) requests.push(r.url()); });
    await page.goto(url, { waitUntil: "load" });
    const layout = await page.evaluate(() => {
      const line = document.createElement("span");
      line.textContent = "x";
      document.querySelector("main p").appendChild(line);
      const lineHeight = line.getBoundingClientRect().height;
      line.remove();
      const figures = [...document.querySelectorAll("figure")].map((f) => {
        const r = f.querySelector("svg").getBoundingClientRect();
        return { id: f.closest("section").id, width: r.width, height: r.height };
      });
      const maths = [...document.querySelectorAll("details[open] math")];
      const heights = maths.map((m) => m.getBoundingClientRect().height);
      const displays = [...new Set(maths.map((m) => getComputedStyle(m).display))];
      const sections = [...document.querySelectorAll("nav#contents a")].map((a) =>
        document.getElementById(a.getAttribute("href").slice(1)) !== null);
      return { lineHeight, figures, mathCount: maths.length, tallestMath: Math.max(...heights),
        mathDisplays: displays, contents: sections.length, contentsResolved: sections.every((s) => s) };
    });
    await page.screenshot({ path: path.join(shots, "page-top.png") });
    const playback = page.locator("figure.playback").first();
    await playback.scrollIntoViewIfNeeded();
    const read = () => playback.evaluate((f) => ({
      points: f.querySelector("polyline.arm").getAttribute("points"),
      readout: f.querySelector("output").textContent,
      controlsShown: !f.querySelector(".controls").hidden,
    }));
    const before = await read();
    await playback.evaluate((f) => {
      const slider = f.querySelector("input[type=range]");
      slider.value = String(Math.floor(Number(slider.max) / 3));
      slider.dispatchEvent(new Event("input", { bubbles: true }));
    });
    const after = await read();
    await playback.screenshot({ path: path.join(shots, "playback.png") });
    const figures = page.locator("figure");
    const count = await figures.count();
    for (let k = 0; k < count; k++) {
      await figures.nth(k).screenshot({ path: path.join(shots, `figure-${String(k + 1).padStart(2, "0")}.png`) });
    }
    await page.screenshot({ path: path.join(shots, "page.png"), fullPage: true });
    console.log(JSON.stringify({ errors, requests, ...layout, before, after }));
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
})().catch((e) => { console.error(String(e && e.stack || e)); process.exit(1); });
