// Browser end-to-end test of the release site (cargo xtask test runs it).
//
//   node tests/browser/run.mjs DIST_DIR GOLDEN_PNG
//
// Serves DIST_DIR on 127.0.0.1, opens it in Debian's Chromium twice (WebGPU
// on, then WebGPU unavailable so the app must fall back to WebGL2), waits for
// the first frame, screenshots the viewport and checks the crate is drawn
// (loosely against the native golden), records the backend and the time to
// first frame, checks the Hills and Waves water moves, and fails on any
// console error. Prints one line per check and
// `browser: N passed, M failed` last.

import { CONFIGS, launch, serve } from './chromium.mjs';
import * as product from './product.mjs';
import {
  checkExercise, checkMipExercise, checkShaderDeviceLoss, checkShaderExercise, checkTargetExercise,
} from './exercises.mjs';
import { checkPresenting } from './present.mjs';
import { PNG } from 'pngjs';
import fs from 'node:fs';
import path from 'node:path';

const [distDir, goldenPath] = process.argv.slice(2);
if (!distDir || !goldenPath) {
  console.error('usage: node run.mjs DIST_DIR GOLDEN_PNG');
  process.exit(2);
}
const outDir = path.resolve('target/browser');
fs.mkdirSync(outDir, { recursive: true });

const FIRST_FRAME_TIMEOUT_MS = 180_000;
const CLEAR_COLOR = [176, 196, 222]; // LightSteelBlue, the clear colour of every scene

// Loose picture statistics: share of background pixels, share of wood-brown
// pixels and their mean colour. Both the screenshot and the golden show the
// crate on LightSteelBlue; their sizes and aspect ratios differ.
function stats(png) {
  let background = 0, wood = 0;
  const woodSum = [0, 0, 0];
  const total = png.width * png.height;
  for (let i = 0; i < total * 4; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (Math.abs(r - CLEAR_COLOR[0]) < 10 && Math.abs(g - CLEAR_COLOR[1]) < 10 && Math.abs(b - CLEAR_COLOR[2]) < 10) {
      background++;
    } else if (r > g && g > b && r - b > 40) {
      wood++;
      woodSum[0] += r; woodSum[1] += g; woodSum[2] += b;
    }
  }
  return {
    background: background / total,
    wood: wood / total,
    woodMean: woodSum.map((s) => (wood ? s / wood : 0)),
  };
}

// Opens `url` in a new page of `context`, waits for the first frame and
// returns the page and the status the app reported.
async function openApp(context, url, consoleErrors) {
  const page = await context.newPage();
  page.on('console', (message) => {
    // The app logs GPU validation errors (a shader the browser refuses) as warnings: they fail a check too.
    if (message.type() === 'error' || /GPU error/.test(message.text())) consoleErrors.push(message.text());
  });
  page.on('pageerror', (error) => consoleErrors.push(`uncaught: ${error.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.texelStatus?.firstFrameMs !== undefined || !document.getElementById('texel-failure').hidden,
    null, { timeout: FIRST_FRAME_TIMEOUT_MS });
  const status = await page.evaluate(() => window.texelStatus ?? { failure: document.getElementById('texel-failure').textContent });
  if (status.failure) throw new Error(`the page shows its failure message: ${status.failure}`);
  return { page, status };
}

function viewportShot(page, status) {
  const [x, y, width, height] = status.viewport;
  return page.screenshot({ clip: { x, y, width, height } });
}

// The Hills and Waves scene animates: two screenshots a moment apart differ.
async function checkAnimation(config, context, baseUrl) {
  const consoleErrors = [];
  const { page, status } = await openApp(context, `${baseUrl}#scene=hills-waves`, consoleErrors);
  await page.waitForTimeout(300);
  const first = PNG.sync.read(await viewportShot(page, status));
  await page.waitForTimeout(1500);
  const secondShot = await viewportShot(page, status);
  fs.writeFileSync(path.join(outDir, `hills-waves-${config.name}.png`), secondShot);
  const second = PNG.sync.read(secondShot);
  let changed = 0;
  for (let i = 0; i < first.data.length; i += 4) {
    if (first.data[i] !== second.data[i] || first.data[i + 1] !== second.data[i + 1] || first.data[i + 2] !== second.data[i + 2]) changed++;
  }
  const share = changed / (first.width * first.height);
  const problems = [];
  if (share < 0.01) problems.push(`only ${(share * 100).toFixed(2)}% of the viewport changed in 1.5 s: the water is not moving`);
  if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
  await page.close();
  return { ok: problems.length === 0, summary: { config: `${config.name} hills-waves`, changed: +share.toFixed(3) }, problems };
}

// Share of the viewport's pixels for which `test(r, g, b)` holds.
function share(png, test) {
  let count = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (test(png.data[i], png.data[i + 1], png.data[i + 2])) count++;
  }
  return count / (png.width * png.height);
}

// The sampler lab's two scenes: Address modes shows nine copies of its red
// "F" with light frames on dark grey; Filtering shows a black and white
// checkerboard plane under the LightSteelBlue sky.
async function checkSamplerScenes(config, context, baseUrl) {
  const results = [];
  const scenes = [
    ['address-modes', (png) => {
      const letter = share(png, (r, g, b) => r > 180 && g < 70 && b < 70);
      const frame = share(png, (r, g, b) => r > 220 && g > 220 && b > 220);
      const problems = [];
      if (letter < 0.03) problems.push(`only ${(letter * 100).toFixed(1)}% of the viewport shows the red letter`);
      if (frame < 0.01) problems.push(`only ${(frame * 100).toFixed(1)}% shows the light frames`);
      return { measured: { letter: +letter.toFixed(3), frame: +frame.toFixed(3) }, problems };
    }],
    ['filtering', (png) => {
      const sky = share(png, (r, g, b) => Math.abs(r - CLEAR_COLOR[0]) < 12 && Math.abs(g - CLEAR_COLOR[1]) < 12 && Math.abs(b - CLEAR_COLOR[2]) < 12);
      const dark = share(png, (r, g, b) => r < 50 && g < 50 && b < 50);
      const light = share(png, (r, g, b) => r > 200 && g > 200 && b > 200);
      const problems = [];
      if (sky < 0.15 || sky > 0.8) problems.push(`the sky covers ${(sky * 100).toFixed(1)}% of the viewport`);
      if (dark < 0.05 || light < 0.05) problems.push(`the checkerboard is missing: ${(dark * 100).toFixed(1)}% dark, ${(light * 100).toFixed(1)}% light`);
      return { measured: { sky: +sky.toFixed(3), dark: +dark.toFixed(3), light: +light.toFixed(3) }, problems };
    }],
  ];
  for (const [scene, judge] of scenes) {
    const consoleErrors = [];
    const { page, status } = await openApp(context, `${baseUrl}#scene=${scene}`, consoleErrors);
    await page.waitForTimeout(500);
    const shot = await viewportShot(page, status);
    fs.writeFileSync(path.join(outDir, `${scene}-${config.name}.png`), shot);
    const { measured, problems } = judge(PNG.sync.read(shot));
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
    results.push({ ok: problems.length === 0, summary: { config: `${config.name} ${scene}`, ...measured }, problems });
  }
  return results;
}

// Normal mapping on and off (the lecture's "Without / With normal mapping"),
// with the light held still: the bricks' pixels must differ.
async function checkNormalMapping(config, context, baseUrl) {
  const still = 'set=normal_map.layout=stand&set=normal_map.camera=orbit';
  const shots = [];
  const consoleErrors = [];
  for (const [label, link] of [['on', still], ['off', `${still}&set=normal_map.enabled=false`]]) {
    const { page, status } = await openApp(context, `${baseUrl}#scene=normal-map&${link}`, consoleErrors);
    await page.waitForTimeout(500);
    const shot = await viewportShot(page, status);
    fs.writeFileSync(path.join(outDir, `normal-map-${label}-${config.name}.png`), shot);
    shots.push(PNG.sync.read(shot));
    await page.close();
  }
  const [on, off] = shots;
  let bricks = 0, changed = 0;
  for (let i = 0; i < on.data.length && i < off.data.length; i += 4) {
    const [r, g, b] = [off.data[i], off.data[i + 1], off.data[i + 2]];
    if (r > 110 && r > g + 40 && r > b + 40) {
      bricks++;
      const gap = Math.max(...[0, 1, 2].map((c) => Math.abs(on.data[i + c] - off.data[i + c])));
      if (gap > 8) changed++;
    }
  }
  const brickShare = bricks / (on.width * on.height);
  const changedShare = bricks ? changed / bricks : 0;
  const problems = [];
  if (brickShare < 0.03) problems.push(`only ${(brickShare * 100).toFixed(1)}% of the viewport shows bricks`);
  if (changedShare < 0.1) problems.push(`only ${(changedShare * 100).toFixed(1)}% of the brick pixels change with normal mapping`);
  if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
  return { ok: problems.length === 0, summary: { config: `${config.name} normal-map on/off`, bricks: +brickShare.toFixed(3), changed: +changedShare.toFixed(3) }, problems };
}

// A tiny uncompressed DDS (legacy header, A8B8G8R8 masks): `side` x `side` texels of one colour.
function solidDds(side, [r, g, b, a]) {
  const header = new DataView(new ArrayBuffer(128));
  header.setUint32(0, 0x20534444, true); // "DDS "
  header.setUint32(4, 124, true); // dwSize
  header.setUint32(8, 0x1 | 0x2 | 0x4 | 0x8 | 0x1000, true); // CAPS HEIGHT WIDTH PITCH PIXELFORMAT
  header.setUint32(12, side, true);
  header.setUint32(16, side, true);
  header.setUint32(20, side * 4, true);
  header.setUint32(76, 32, true); // ddspf.dwSize
  header.setUint32(80, 0x41, true); // RGB | ALPHAPIXELS
  header.setUint32(88, 32, true);
  header.setUint32(92, 0x000000ff, true);
  header.setUint32(96, 0x0000ff00, true);
  header.setUint32(100, 0x00ff0000, true);
  header.setUint32(104, 0xff000000, true);
  header.setUint32(108, 0x1000, true); // DDSCAPS_TEXTURE
  const bytes = new Uint8Array(128 + side * side * 4);
  bytes.set(new Uint8Array(header.buffer), 0);
  for (let i = 128; i < bytes.length; i += 4) bytes.set([r, g, b, a], i);
  return Array.from(bytes);
}

// Drops `bytes` as a file named `name` on the app's canvas, as a user would.
// The book's NormalMap demo: the sky cube map above the horizon, and the
// first-person camera walking while W is held.
async function checkBookNormalMap(config, context, baseUrl) {
  const consoleErrors = [];
  const { page, status } = await openApp(context, `${baseUrl}#scene=normal-map`, consoleErrors);
  await page.waitForTimeout(500);
  const before = PNG.sync.read(await viewportShot(page, status));
  const [x, y, width, height] = status.viewport;
  // A click gives the canvas the keyboard (it does not turn the camera: no drag).
  await page.mouse.click(x + width / 2, y + height / 2);
  await page.keyboard.down('w');
  await page.waitForTimeout(1000);
  await page.keyboard.up('w');
  await page.waitForTimeout(300);
  const walkedShot = await viewportShot(page, status);
  fs.writeFileSync(path.join(outDir, `normal-map-book-walked-${config.name}.png`), walkedShot);
  const walked = PNG.sync.read(walkedShot);
  // The top tenth of the picture is sky: blue or cloud white, never the clear colour alone.
  let sky = 0, top = 0;
  for (let row = 0; row < Math.floor(before.height / 10); row++) {
    for (let col = 0; col < before.width; col++) {
      const i = 4 * (row * before.width + col);
      const [r, g, b] = [before.data[i], before.data[i + 1], before.data[i + 2]];
      top++;
      if (b >= r && b > 150 && !(r === 176 && g === 196 && b === 222)) sky++;
    }
  }
  let changed = 0;
  for (let i = 0; i < before.data.length && i < walked.data.length; i += 4) {
    if (Math.abs(before.data[i] - walked.data[i]) + Math.abs(before.data[i + 1] - walked.data[i + 1]) > 12) changed++;
  }
  const skyShare = sky / top, changedShare = changed / (before.width * before.height);
  const problems = [];
  if (skyShare < 0.8) problems.push(`only ${(skyShare * 100).toFixed(1)}% of the top of the picture is sky`);
  if (changedShare < 0.02) problems.push(`holding W changed only ${(changedShare * 100).toFixed(1)}% of the picture`);
  if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
  await page.close();
  return { ok: problems.length === 0, summary: { config: `${config.name} normal-map book layout`, sky: +skyShare.toFixed(3), walked: +changedShare.toFixed(3) }, problems };
}

// The colour-space split view: the same crate, the left half as the book
// (UNORM, lit on the stored bytes) darker than the right half (sRGB-correct).
async function checkColourSpace(config, context, baseUrl) {
  const consoleErrors = [];
  const { page, status } = await openApp(context, `${baseUrl}#scene=crate&set=split_view=true`, consoleErrors);
  await page.waitForTimeout(500);
  const shot = PNG.sync.read(await viewportShot(page, status));
  const mean = (fromCol, toCol) => {
    let sum = 0, n = 0;
    for (let row = 0; row < shot.height; row++) {
      for (let col = fromCol; col < toCol; col++) {
        const i = 4 * (row * shot.width + col);
        const [r, g, b] = [shot.data[i], shot.data[i + 1], shot.data[i + 2]];
        if (r > g && g > b && r - b > 30) { sum += r; n++; }
      }
    }
    return n ? sum / n : 0;
  };
  const half = Math.floor(shot.width / 2);
  const [book, srgb] = [mean(0, half), mean(half, shot.width)];
  const problems = [];
  if (!(srgb > book + 10)) problems.push(`the sRGB-correct half (${srgb.toFixed(1)}) is not brighter than the book's (${book.toFixed(1)})`);
  if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
  await page.close();
  return { ok: problems.length === 0, summary: { config: `${config.name} colour space split`, book: +book.toFixed(1), srgb: +srgb.toFixed(1) }, problems };
}

// The texel inspector from a link: the Crate's centre pixel, the moving
// water of Hills and Waves and the Filtering scene's receding plane; the CPU
// reference equals what the GPU sampled.
async function checkInspector(config, context, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} inspector` };
  for (const [scene, at, object, tolerance] of [['crate', '0.5,0.5', 'box', 1e-5], ['hills-waves', '0.8,0.85', 'water', 0.12], ['filtering', 'click', 'ground plane', 2.5 / 255]]) {
    const consoleErrors = [];
    const link = at === 'click' ? `${baseUrl}#scene=${scene}` : `${baseUrl}#scene=${scene}&inspect=${at}`;
    const { page, status } = await openApp(context, link, consoleErrors);
    if (at === 'click') {
      // As a student does it: I over the picture switches the inspector on, then a click.
      const [x, y, width, height] = status.viewport;
      // The first click gives the canvas the keyboard (with the inspector off it inspects nothing).
      await page.mouse.click(x + 0.3 * width, y + 0.7 * height);
      await page.waitForTimeout(400);
      await page.keyboard.press('i');
      await page.waitForTimeout(400);
      await page.mouse.click(x + 0.3 * width, y + 0.7 * height);
    }
    try {
      await page.waitForFunction(() => window.texelInspection !== undefined, null, { timeout: 30000 });
    } catch {
      problems.push(`${scene}: no inspection report arrived`);
      await page.close();
      continue;
    }
    const report = await page.evaluate(() => window.texelInspection);
    summary[scene] = { object: report.object, difference: report.difference, taps: report.reference.report.taps.length };
    if (report.object !== object) problems.push(`${scene}: inspected ${report.object}, expected ${object}`);
    if (!(report.difference <= tolerance)) problems.push(`${scene}: |GPU - CPU| = ${report.difference} > ${tolerance}`);
    if (!(report.lit_difference < 2e-3)) problems.push(`${scene}: lit colour differs by ${report.lit_difference}`);
    if (!(report.reference.report.taps.length >= 1)) problems.push(`${scene}: the report lists no taps`);
    if (consoleErrors.length) problems.push(`${scene}: console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
  }
  return { ok: problems.length === 0, summary, problems };
}

async function dropFile(page, name, bytes) {
  await page.evaluate(([name, bytes]) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([new Uint8Array(bytes)], name, { type: 'application/octet-stream' }));
    const canvas = document.getElementById('texel-canvas');
    for (const type of ['dragenter', 'dragover', 'drop']) {
      canvas.dispatchEvent(new DragEvent(type, { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }
  }, [name, bytes]);
}

// A JPEG dropped on the Crate becomes its texture: the browser decodes it
// (the site carries no JPEG decoder of its own), so the crate turns red.
async function checkJpegTexture(config, context, baseUrl) {
  const consoleErrors = [];
  const { page, status } = await openApp(context, `${baseUrl}#scene=crate`, consoleErrors);
  await page.waitForTimeout(500);
  const red = (png) => share(png, (r, g, b) => r > 150 && g < 80 && b < 80);
  const jpeg = await page.evaluate(async () => {
    const canvas = new OffscreenCanvas(64, 64);
    const context = canvas.getContext('2d');
    context.fillStyle = 'rgb(220, 30, 30)';
    context.fillRect(0, 0, 64, 64);
    const blob = await canvas.convertToBlob({ type: 'image/jpeg', quality: 0.95 });
    return Array.from(new Uint8Array(await blob.arrayBuffer()));
  });
  await dropFile(page, 'red.jpg', jpeg);
  let after = null;
  for (let tries = 0; tries < 20 && !(after && red(after) > 0.05); tries++) {
    await page.waitForTimeout(300);
    after = PNG.sync.read(await viewportShot(page, status));
  }
  const shot = await viewportShot(page, status);
  fs.writeFileSync(path.join(outDir, `crate-jpeg-${config.name}.png`), shot);
  const redShare = red(PNG.sync.read(shot));
  const problems = [];
  if (redShare < 0.05) problems.push(`after dropping a red JPEG only ${(redShare * 100).toFixed(1)}% of the picture is red`);
  if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
  await page.close();
  return { ok: problems.length === 0, summary: { config: `${config.name} jpeg texture`, red: +redShare.toFixed(3), bytes: jpeg.length }, problems };
}

// The DDS viewer shows its generated BC1 crate, then a dropped file; a
// broken file gets a message and the picture stays.
async function checkDdsViewer(config, context, baseUrl) {
  const consoleErrors = [];
  const { page, status } = await openApp(context, `${baseUrl}#scene=dds-viewer`, consoleErrors);
  await page.waitForTimeout(500);
  const wood = (png) => share(png, (r, g, b) => r > g && g > b && r - b > 40);
  const green = (png) => share(png, (r, g, b) => g > 180 && r < 60 && b < 60);
  const before = PNG.sync.read(await viewportShot(page, status));
  await dropFile(page, 'green.dds', solidDds(16, [20, 220, 30, 255]));
  await page.waitForTimeout(1000);
  const dropped = await viewportShot(page, status);
  fs.writeFileSync(path.join(outDir, `dds-viewer-dropped-${config.name}.png`), dropped);
  const after = PNG.sync.read(dropped);
  await dropFile(page, 'broken.dds', [0x44, 0x44, 0x53, 0x20, 1, 2, 3]);
  await page.waitForTimeout(1000);
  const still = PNG.sync.read(await viewportShot(page, status));
  const problems = [];
  // The sample files of every kind ship with the site and are fetched only when chosen.
  const samples = await page.evaluate(async () => {
    const names = ['sample_cube.dds', 'sample_array.dds', 'sample_volume.dds', 'sample_bricks_bc7.dds'];
    const sizes = await Promise.all(names.map((n) => fetch(`assets/textures/${n}`).then((r) => (r.ok ? r.arrayBuffer() : null))));
    return sizes.map((b) => (b ? b.byteLength : 0));
  });
  if (samples.some((n) => n < 128)) problems.push(`sample files missing from the site: ${samples}`);
  if (wood(before) < 0.2) problems.push(`the generated crate texture covers only ${(wood(before) * 100).toFixed(1)}% of the viewport`);
  if (green(after) < 0.2) problems.push(`the dropped green DDS covers only ${(green(after) * 100).toFixed(1)}% of the viewport`);
  if (green(still) < 0.2) problems.push('a broken file replaced the picture');
  const failures = consoleErrors.filter((e) => !/broken\.dds/.test(e));
  if (failures.length) problems.push(`console errors: ${failures.join(' | ')}`);
  await page.close();
  return { ok: problems.length === 0, summary: { config: `${config.name} dds-viewer`, wood: +wood(before).toFixed(3), dropped: +green(after).toFixed(3) }, problems };
}

// The lecture track: every lesson's link opens the app on that lesson (its
// scene drawn, the lesson reported back) with no console error.
async function checkLessons(config, context, baseUrl) {
  const consoleErrors = [];
  const first = await openApp(context, `${baseUrl}#lesson=textures-and-formats`, consoleErrors);
  const lessons = first.status.lessons ?? [];
  await first.page.close();
  const problems = [];
  if (lessons.length < 20) problems.push(`the app reports ${lessons.length} lessons`);
  const walked = [];
  for (const id of lessons) {
    const { page, status } = await openApp(context, `${baseUrl}#lesson=${id}`, consoleErrors);
    await page.waitForTimeout(200);
    const shot = PNG.sync.read(await viewportShot(page, status));
    // A drawn scene has more than a handful of colours in its viewport.
    const colours = new Set();
    for (let i = 0; i < shot.data.length && colours.size < 64; i += 4 * 97) colours.add(`${shot.data[i]},${shot.data[i + 1]},${shot.data[i + 2]}`);
    if (status.lesson !== id) problems.push(`#lesson=${id} opened lesson ${status.lesson}`);
    if (colours.size < 8) problems.push(`lesson ${id}: the viewport shows only ${colours.size} colours`);
    const link = await page.evaluate(() => window.location.hash);
    if (!link.includes(`lesson=${id}`)) problems.push(`lesson ${id}: the address reads ${link}`);
    walked.push(id);
    await page.close();
  }
  // Pipelines no lesson starts with: the grids' uv rule.
  for (const link of ['#scene=shapes&set=grid_uv=true', '#scene=hills-waves&set=grid_uv=true']) {
    const { page } = await openApp(context, `${baseUrl}${link}`, consoleErrors);
    await page.waitForTimeout(300);
    await page.close();
  }
  if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
  return { ok: problems.length === 0, summary: { config: `${config.name} lessons`, walked: walked.length }, problems };
}

// Neither backend: the app shows its plain message instead of a blank page.
async function checkFailureMessage(config, context, url) {
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => !document.getElementById('texel-failure').hidden, null, { timeout: FIRST_FRAME_TIMEOUT_MS });
  const text = await page.evaluate(() => document.getElementById('texel-failure').textContent);
  fs.writeFileSync(path.join(outDir, `${config.name}.png`), await page.screenshot());
  const problems = config.expectFailure.test(text) ? [] : [`the failure message reads: ${text}`];
  return [{ ok: problems.length === 0, summary: { config: config.name, message: text.slice(0, 120) }, problems }];
}

const TOOLS = { launch, openApp, viewportShot, share, outDir };

async function check(config, url, golden) {
  const context = await launch(config, {});
  const consoleErrors = [];
  try {
    if (config.expectFailure) return await checkFailureMessage(config, context, url);
    const started = Date.now();
    const { page, status } = await openApp(context, url, consoleErrors);
    // A few more frames so the screenshot shows a settled picture.
    await page.waitForTimeout(500);
    const shot = await viewportShot(page, status);
    const shotPath = path.join(outDir, `crate-${config.name}.png`);
    fs.writeFileSync(shotPath, shot);
    const seen = stats(PNG.sync.read(shot));

    const problems = [];
    if (status.backend !== config.backend) problems.push(`backend is ${status.backend}, expected ${config.backend}`);
    if (seen.background < 0.3 || seen.background > 0.97) problems.push(`background covers ${(seen.background * 100).toFixed(1)}% of the viewport`);
    if (seen.wood < 0.03) problems.push(`only ${(seen.wood * 100).toFixed(1)}% of the viewport is crate-coloured`);
    const colourGap = Math.max(...seen.woodMean.map((c, i) => Math.abs(c - golden.woodMean[i])));
    if (colourGap > 25) problems.push(`crate colour ${seen.woodMean.map(Math.round)} is far from the golden's ${golden.woodMean.map(Math.round)}`);
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    const summary = {
      config: config.name, backend: status.backend, adapter: status.adapter,
      firstFrameMs: Math.round(status.firstFrameMs), wallMs: Date.now() - started,
      background: +seen.background.toFixed(3), wood: +seen.wood.toFixed(3), screenshot: shotPath,
    };
    await page.close();
    checkSeconds.push({ config: config.name, name: 'first visit (the Crate)', seconds: (Date.now() - started) / 1000 });
    const results = [{ ok: problems.length === 0, summary, problems }];
    // TEXEL_BROWSER_ONLY=checkPhone,checkLanguages runs only those product checks (while working on them).
    const only = process.env.TEXEL_BROWSER_ONLY?.split(',');
    if (only) {
      for (const name of only) results.push(await ({ ...product, checkExercise, checkShaderExercise, checkTargetExercise, checkMipExercise, checkShaderDeviceLoss, checkPresenting, checkJpegTexture: (c, t, b) => t.launch(c, {}).then(async (ctx) => { try { return await checkJpegTexture(c, ctx, b); } finally { await ctx.close(); } }) })[name](config, TOOLS, url.split("#")[0]));
      return results;
    }
    const base = url.split('#')[0];
    // Each check's wall time, printed at the end (where the browser tests' minutes go).
    const timed = async (name, run) => {
      const started = Date.now();
      try {
        return await run();
      } finally {
        checkSeconds.push({ config: config.name, name, seconds: (Date.now() - started) / 1000 });
      }
    };
    for (const [name, run] of [['animation', checkAnimation], ['sampler scenes', checkSamplerScenes],
      ['normal mapping', checkNormalMapping], ['book normal map', checkBookNormalMap], ['colour space', checkColourSpace],
      ['inspector', checkInspector], ['dds viewer', checkDdsViewer], ['jpeg texture', checkJpegTexture], ['lessons', checkLessons]]) {
      results.push(...[await timed(name, () => run(config, context, base))].flat());
    }
    for (const productCheck of [product.checkLanguages, product.checkPersistenceAndLinks, product.checkDesktopLayouts,
      product.checkPhone, product.checkScreenshot, product.checkDeviceLoss, product.checkContentSecurity, checkExercise,
      checkShaderExercise, checkTargetExercise, checkMipExercise, checkShaderDeviceLoss, checkPresenting]) {
      try {
        results.push(await timed(productCheck.name, () => productCheck(config, TOOLS, base)));
      } catch (error) {
        results.push({ ok: false, summary: { config: `${config.name} ${productCheck.name}` }, problems: [error.message] });
      }
    }
    return results;
  } finally {
    await context.close();
  }
}

const checkSeconds = [];
const golden = stats(PNG.sync.read(fs.readFileSync(goldenPath)));
const server = await serve(distDir);
const url = `http://127.0.0.1:${server.address().port}/index.html#scene=crate`;
let passed = 0, failed = 0;
for (const config of CONFIGS) {
  try {
    for (const { ok, summary, problems } of await check(config, url, golden)) {
      console.log(`${ok ? 'ok' : 'FAILED'} ${summary.config}: ${JSON.stringify(summary)}`);
      for (const problem of problems) console.log(`  - ${problem}`);
      ok ? passed++ : failed++;
    }
  } catch (error) {
    console.log(`FAILED ${config.name}: ${error.message}`);
    failed++;
  }
}
server.close();
for (const { config, name, seconds } of checkSeconds.sort((a, b) => b.seconds - a.seconds)) {
  console.log(`time ${config} ${name}: ${seconds.toFixed(1)} s`);
}
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
