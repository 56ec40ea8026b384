// The browser benchmark (cargo xtask bench runs it):
//
//   node tests/browser/bench.mjs SITE_DIST BARE_DIST OUT_JSON SCENES_JSON [PROFILE_DIST]
//
// SCENES_JSON is what `texel scenes --json` prints: the topics' list is the
// only list of scenes (the benchmark keeps none of its own).
//
// In headless Chromium, on WebGPU and on WebGL2 (the same flags as the
// browser tests), for the bare eframe + wgpu page (crates/bare-shell, built
// with the same profile in the same run) and for every Texel Lab scene:
//
// - time to first frame: `window.texelStatus.firstFrameMs`, which both pages
//   write the same way (the end of the first frame's UI code, in
//   performance.now() milliseconds since navigation began), each run in a
//   fresh profile (an empty cache: a first visit); the median of the runs;
// - frames per second over 5 s and the mean CPU ms per frame spent in the
//   app's own `ui` (update + encode + egui layout), from the counters both
//   pages keep in `window.texelBench` (made before the page starts, which
//   also turns Texel Lab's frame overlay on, so every frame is redrawn),
//   with Texel Lab's split of it (panels, viewport, the rest, and the side
//   panel's sections); for some scenes again in a 640 x 360 window, where
//   the side panel is the same and the picture has a sixth of the pixels.
//
// - with PROFILE_DIST (the same site built with its function names kept,
//   `cargo xtask bench` builds it), Chrome's CPU profiler through the
//   DevTools protocol, once per scene in the small window: from navigation
//   to the first frame, then 5 s of frames; the hot spots by self time and
//   the app's and egui's functions by time inside them (shares of the
//   samples that were not idle).
//
// Writes OUT_JSON: { chromium, configs: [{ name, backend, adapter, bare, bareAgain, scenes: [{ scene, ...figures }] }] }.

import { CONFIGS, launch, serve } from './chromium.mjs';
import fs from 'node:fs';

const [siteDir, bareDir, outJson, scenesJson, profileDir] = process.argv.slice(2);
if (!siteDir || !bareDir || !outJson || !scenesJson) {
  console.error('usage: node bench.mjs SITE_DIST BARE_DIST OUT_JSON SCENES_JSON');
  process.exit(2);
}

const SCENES = JSON.parse(fs.readFileSync(scenesJson, 'utf8')).map((scene) => scene.name);
// First-frame runs: more for the two pages the budget compares, fewer for the other scenes.
const RUNS = Number(process.env.TEXEL_BENCH_RUNS ?? 5);
const SCENE_RUNS = Number(process.env.TEXEL_BENCH_SCENE_RUNS ?? 3);
const STEADY_MS = 5000;
// Every scene is measured again in a small window (the side panel the same, the picture smaller).
const SMALL_WINDOW = { width: 640, height: 360 };
const TIMEOUT_MS = 180_000;

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};

// One fresh visit: the first-frame time, and (when `steady`) 5 s of frames.
async function visit(config, url, steady, options = {}) {
  const context = await launch(config, options);
  try {
    const page = await context.newPage();
    const errors = [];
    page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
    page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
    await page.addInitScript(() => { window.texelBench = {}; });
    await page.goto(url);
    await page.waitForFunction(() => window.texelStatus?.firstFrameMs !== undefined, null, { timeout: TIMEOUT_MS });
    const status = await page.evaluate(() => window.texelStatus);
    // Where the time went: the start-up milestones both pages mark (ms since navigation).
    const startup = await page.evaluate(() => (window.texelStartup ?? []).map(({ phase, ms }) => ({ phase, ms: Math.round(ms) })));
    const result = { firstFrameMs: status.firstFrameMs, backend: status.backend, adapter: status.adapter, startup, errors };
    if (steady) {
      // Let start-up settle (the first frames compile pipelines), then count.
      await page.waitForTimeout(1000);
      const read = () => page.evaluate(() => ({ t: performance.now(), ...window.texelBench }));
      const before = await read();
      await page.waitForTimeout(STEADY_MS);
      const after = await read();
      const frames = after.frames - before.frames;
      result.fps = (frames * 1000) / (after.t - before.t);
      result.cpuMs = frames > 0 ? (after.cpuMsTotal - before.cpuMsTotal) / frames : null;
      // Texel Lab's breakdown: the panels, the viewport (scene encode + submit), the rest.
      if (frames > 0 && after.cpuMsParts && before.cpuMsParts) {
        const part = (key) => (after.cpuMsParts[key] - before.cpuMsParts[key]) / frames;
        result.cpuParts = { panels: part('panels'), viewport: part('viewport') };
        result.cpuParts.rest = result.cpuMs - result.cpuParts.panels - result.cpuParts.viewport;
        // The side panel's sections (app/settings.rs laps), per frame.
        const sections = {};
        for (const [id, ms] of Object.entries(after.cpuMsParts.sections ?? {})) {
          sections[id] = (ms - (before.cpuMsParts.sections?.[id] ?? 0)) / frames;
        }
        result.cpuParts.sections = sections;
      }
    }
    return result;
  } finally {
    await context.close();
  }
}

// A profile's hot spots: functions by self time, and the app's and egui's by
// time inside them, as shares of the samples that were not idle.
function hotSpots(profile, top = 12) {
  const nodes = new Map(profile.nodes.map((node) => [node.id, node]));
  const parent = new Map();
  for (const node of profile.nodes) for (const child of node.children ?? []) parent.set(child, node.id);
  // Rust's names without their hash; JavaScript's with their file.
  const name = (node) => {
    const frame = node.callFrame;
    const fn = (frame.functionName || '(anonymous)').replace(/::h[0-9a-f]{16}$/, '');
    return frame.url && !frame.url.includes('.wasm') && !fn.startsWith('(') ? `${fn} (${frame.url.split('/').pop()})` : fn;
  };
  const self = new Map();
  const inside = new Map();
  let busy = 0;
  let idle = 0;
  for (const id of profile.samples) {
    const node = nodes.get(id);
    const leaf = name(node);
    if (leaf === '(idle)') { idle++; continue; }
    busy++;
    self.set(leaf, (self.get(leaf) ?? 0) + 1);
    const seen = new Set();
    for (let at = id; at !== undefined; at = parent.get(at)) seen.add(name(nodes.get(at)));
    for (const fn of seen) inside.set(fn, (inside.get(fn) ?? 0) + 1);
  }
  const share = (count) => Math.round((1000 * count) / Math.max(busy, 1)) / 10;
  const ranked = (map, keep) => [...map].filter(([fn]) => keep(fn)).sort((a, b) => b[1] - a[1]).slice(0, top).map(([fn, n]) => [fn, share(n)]);
  const ours = (fn) => /texel_|frame_ui|settings_ui|eframe::|egui_wgpu::|epaint::tessellat|egui::context::Context::run/.test(fn);
  const ms = (profile.endTime - profile.startTime) / 1000;
  const busyShare = Math.round((100 * busy) / Math.max(busy + idle, 1));
  return { ms: Math.round(ms), busyShare, self: ranked(self, () => true), inside: ranked(inside, ours) };
}

// One fresh visit to the profiling build in the small window, profiled from
// navigation to the first frame, then over 5 s of frames.
async function profiled(config, url) {
  const context = await launch(config, { viewport: SMALL_WINDOW });
  try {
    const page = await context.newPage();
    await page.addInitScript(() => { window.texelBench = {}; });
    // A page of the same origin first, so the app's navigation stays in the profiled renderer.
    await page.goto(new URL('profiling-starts-here', url).href).catch(() => {});
    const cdp = await context.newCDPSession(page);
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
    await cdp.send('Profiler.start');
    await page.goto(url);
    await page.waitForFunction(() => window.texelStatus?.firstFrameMs !== undefined, null, { timeout: TIMEOUT_MS });
    const startup = await cdp.send('Profiler.stop').then(({ profile }) => hotSpots(profile), (error) => ({ error: String(error) }));
    await page.waitForTimeout(1000);
    await cdp.send('Profiler.start');
    await page.waitForTimeout(STEADY_MS);
    const steady = hotSpots((await cdp.send('Profiler.stop')).profile);
    return { startup, steady };
  } finally {
    await context.close();
  }
}

async function measure(config, url, runs) {
  const visits = [];
  for (let run = 0; run < runs; run++) visits.push(await visit(config, url, run === 0));
  const first = visits[0];
  const middle = median(visits.map((v) => v.firstFrameMs));
  // The milestones of the run whose first frame was the median one (or nearest).
  const typical = visits.reduce((best, v) => (Math.abs(v.firstFrameMs - middle) < Math.abs(best.firstFrameMs - middle) ? v : best));
  return {
    firstFrameMs: middle,
    firstFrameRunsMs: visits.map((v) => Math.round(v.firstFrameMs)),
    fps: first.fps,
    startup: typical.startup,
    cpuMs: first.cpuMs,
    cpuParts: first.cpuParts,
    backend: first.backend,
    adapter: first.adapter,
    errors: [...new Set(visits.flatMap((v) => v.errors))],
  };
}

const site = await serve(siteDir);
const bare = await serve(bareDir);
const profiling = profileDir ? await serve(profileDir) : null;
const profileUrl = profiling && `http://127.0.0.1:${profiling.address().port}/index.html`;
const siteUrl = `http://127.0.0.1:${site.address().port}/index.html`;
const bareUrl = `http://127.0.0.1:${bare.address().port}/index.html`;
const report = { configs: [] };
for (const config of CONFIGS.filter((c) => !c.expectFailure)) {
  const entry = { name: config.name, scenes: [] };
  // The baseline first, then the scenes, then the baseline again: drift on a busy machine shows.
  entry.bare = await measure(config, bareUrl, RUNS);
  // The bare page in the small window too: the goal compares the two there.
  const bareSmall = await visit(config, bareUrl, true, { viewport: SMALL_WINDOW });
  entry.bare.smallWindow = { width: SMALL_WINDOW.width, height: SMALL_WINDOW.height, fps: bareSmall.fps, cpuMs: bareSmall.cpuMs };
  console.log(`bench ${config.name} bare shell: ${JSON.stringify(entry.bare)}`);
  for (const scene of SCENES) {
    const runs = scene === SCENES[0] ? RUNS : SCENE_RUNS;
    const figures = { scene, ...(await measure(config, `${siteUrl}#scene=${scene}`, runs)) };
    // The same widgets with a sixth of the picture's pixels: what SwiftShader's
    // rasterising (on the same two cores) adds to the page's CPU figures.
    const small = await visit(config, `${siteUrl}#scene=${scene}`, true, { viewport: SMALL_WINDOW });
    figures.smallWindow = { width: SMALL_WINDOW.width, height: SMALL_WINDOW.height, fps: small.fps, cpuMs: small.cpuMs, cpuParts: small.cpuParts };
    if (profileUrl) figures.profile = await profiled(config, `${profileUrl}#scene=${scene}`);
    entry.scenes.push(figures);
    console.log(`bench ${config.name}: ${JSON.stringify(figures)}`);
  }
  entry.bareAgain = await measure(config, bareUrl, RUNS);
  console.log(`bench ${config.name} bare shell again: ${JSON.stringify(entry.bareAgain)}`);
  entry.backend = entry.scenes[0].backend;
  entry.adapter = entry.scenes[0].adapter;
  if (entry.backend !== config.backend || entry.bare.backend !== undefined && entry.bare.backend !== config.backend) {
    console.log(`bench ${config.name}: ran on ${entry.backend} (expected ${config.backend})`);
  }
  report.configs.push(entry);
}
site.close();
bare.close();
profiling?.close();
fs.writeFileSync(outJson, JSON.stringify(report, null, 1));
console.log(`bench: wrote ${outJson}`);
