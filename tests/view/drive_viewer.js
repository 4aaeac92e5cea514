// Drives a `swarmsense view` page in headless Chromium over the DevTools protocol (through
// --remote-debugging-pipe: no library), and prints what it saw as one JSON object:
//   node drive_viewer.js PAGE.html STEP ROBOT SCREENSHOT.png
// loadMs (page's own navigation-to-ready time), hashes of the canvas at step 0, after
// scrubbing to STEP with the slider, after clicking the "trails" checkbox off and on again,
// the values the panel shows after clicking robot ROBOT, and frames drawn while playing 2 s.
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const os = require("os");
const path = require("path");

const [page, stepText, robotText, screenshot] = process.argv.slice(2);
const step = +stepText, robot = +robotText;
const profile = fs.mkdtempSync(path.join(os.tmpdir(), "viewer-profile-"));
const chrome = spawn("/usr/bin/chromium", ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync", "--remote-debugging-pipe",
  "--user-data-dir=" + profile, "--window-size=1400,1000", "about:blank"], { stdio: ["ignore", "ignore", "ignore", "pipe", "pipe"] });
const timer = setTimeout(() => finish({ error: "timed out" }), 90000);

// --- the protocol: JSON messages separated by NUL bytes on fds 3 (to) and 4 (from) ----------------
let nextId = 0, buffer = "";
const pending = new Map();
chrome.stdio[4].on("data", (chunk) => {
  buffer += chunk.toString("utf8");
  for (let end; (end = buffer.indexOf("\0")) >= 0; buffer = buffer.slice(end + 1)) {
    const message = JSON.parse(buffer.slice(0, end));
    if (message.id && pending.has(message.id)) { pending.get(message.id)(message); pending.delete(message.id); }
  }
});
function send(method, params = {}, sessionId = undefined) {
  return new Promise((resolve, reject) => {
    const id = ++nextId;
    pending.set(id, (m) => (m.error ? reject(new Error(method + ": " + JSON.stringify(m.error))) : resolve(m.result)));
    chrome.stdio[3].write(JSON.stringify({ id, method, params, sessionId }) + "\0");
  });
}
let session;
async function evaluate(expression) {
  const r = await send("Runtime.evaluate", { expression, awaitPromise: true, returnByValue: true }, session);
  if (r.exceptionDetails) throw new Error("page: " + JSON.stringify(r.exceptionDetails));
  return r.result.value;
}
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
async function click(x, y) {
  for (const type of ["mousePressed", "mouseReleased"])
    await send("Input.dispatchMouseEvent", { type, x, y, button: "left", clickCount: 1 }, session);
}
// a hash of the world canvas' pixels
const canvasHash = `(() => { const c = document.getElementById("world"), d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261; for (let i = 0; i < d.length; i += 1) { h ^= d[i]; h = Math.imul(h, 16777619); } return h >>> 0; })()`;
async function until(expression, what) {
  for (let i = 0; i < 400; i++) { if (await evaluate(expression)) return; await sleep(50); }
  throw new Error("waited 20 s for " + what);
}

async function main() {
  const { targetId } = await send("Target.createTarget", { url: "about:blank" });
  session = (await send("Target.attachToTarget", { targetId, flatten: true })).sessionId;
  await send("Page.enable", {}, session);
  await send("Page.navigate", { url: "file://" + path.resolve(page) }, session);
  await until(`document.getElementById("status") && document.getElementById("status").dataset.status !== "loading"`, "the page");
  const out = { status: await evaluate(`document.getElementById("status").dataset.status`) };
  if (out.status !== "ready") return finish(out);
  out.loadMs = await evaluate("viewer.stats().loadMs");
  out.scriptStart = await evaluate("viewer.stats().scriptStart");
  out.decodedAt = await evaluate("viewer.stats().decodedAt");
  const t0 = await evaluate("viewer.stats().ticks"); await sleep(1000); out.idleTicksPerSecond = (await evaluate("viewer.stats().ticks")) - t0;
  out.steps = await evaluate("viewer.steps");
  // the toggles shown, the legend's entries, and the toolbar's height (one row at 1400 px)
  out.toggles = await evaluate(`Array.from(document.querySelectorAll("header input[type=checkbox]"))
    .filter((box) => box.parentElement.style.display !== "none").map((box) => box.id.slice(2))`);
  out.legend = await evaluate(`Array.from(document.querySelectorAll("#legend > span")).map((e) => e.textContent)`);
  out.headerHeight = await evaluate(`document.querySelector("header").getBoundingClientRect().height`);
  out.titleHeight = await evaluate(`document.getElementById("title").getBoundingClientRect().height`);
  out.hashStep0 = await evaluate(canvasHash);
  // scrub with the slider
  await evaluate(`(() => { const s = document.getElementById("scrub"); s.value = ${step}; s.dispatchEvent(new Event("input")); })()`);
  out.stepAfterScrub = await evaluate("viewer.step()");
  out.hashScrubbed = await evaluate(canvasHash);
  // click the trails checkbox off, then on again
  const box = await evaluate(`(() => { const r = document.getElementById("t-trails").getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()`);
  await click(box[0], box[1]);
  out.trailsChecked = await evaluate(`document.getElementById("t-trails").checked`);
  out.hashTrailsOff = await evaluate(canvasHash);
  await click(box[0], box[1]);
  out.hashTrailsOn = await evaluate(canvasHash);
  // click the robot, wait for its network, read the panel
  const [x, y] = await evaluate(`viewer.clientOf(${robot})`);
  await click(x, y);
  await until("viewer.stats().networkLoaded", "the robot's network");
  out.selected = await evaluate("viewer.stats().selected");
  out.panelTitle = await evaluate(`document.getElementById("robot-title").textContent`);
  out.panel = await evaluate(`Array.from(document.querySelectorAll("#robot-values td.v")).map((td) => +td.dataset.value)`);
  // follow the clicked robot: the view centres on it and zooms in
  out.hashBeforeFollow = await evaluate(canvasHash);
  await evaluate(`viewer.setFollow(${robot})`);
  out.hashFollow = await evaluate(canvasHash);
  await evaluate("viewer.setFollow(-1)");
  // play 2 s at 50x (500 steps/s: a new step at every display frame): frames drawn, animation
  // frames and the mean time to draw one
  await evaluate(`(() => { const s = document.getElementById("speed"); s.value = "50"; s.dispatchEvent(new Event("change")); })()`);
  const before = await evaluate("viewer.stats()");
  await evaluate("viewer.setStep(0); viewer.play(true)");
  await sleep(2000);
  await evaluate("viewer.play(false)");
  const after = await evaluate("viewer.stats()");
  out.playFrames = after.framesDrawn - before.framesDrawn;
  out.playTicks = after.ticks - before.ticks;
  out.playDrawMsMean = (after.drawMs - before.drawMs) / Math.max(1, out.playFrames);
  out.stepAfterPlay = await evaluate("viewer.step()");
  const shot = await send("Page.captureScreenshot", { format: "png" }, session);
  if (screenshot) fs.writeFileSync(screenshot, Buffer.from(shot.data, "base64"));
  finish(out);
}
let finished = false;
function finish(out) {
  if (finished) return;
  finished = true;
  clearTimeout(timer);
  process.stdout.write(JSON.stringify(out) + "\n");
  // the profile folder once Chromium has exited
  chrome.on("exit", () => {
    try { fs.rmSync(profile, { recursive: true, force: true }); } catch (e) { /* left in the temporary folder */ }
    process.exit(out.error ? 1 : 0);
  });
  chrome.kill();
}
main().catch((e) => finish({ error: String(e) }));
