// Teaching in class (run.mjs calls this once per backend): P in the app
// opens the audience view as a second page of the site in the same
// browser; the presenter steps through the lecture with PageDown, and the
// audience page reports the same lesson, step and link (state, camera,
// inspected point) a moment later; B blanks it; the pointer over the
// presenter's small copy is a laser dot at the same place of the
// audience's picture; a key pressed in the audience window moves the
// presenter; a reload of the audience page resumes in sync. Screenshots of
// both views at 1920 x 1080 and 1280 x 800 go to target/browser/.
//
// The app reports where a presentation is as `window.texelPresent`
// ({ view, lesson, step, link, blank, laser, ... }).

import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';

const present = (page) => page.evaluate(() => window.texelPresent ?? null);

// Waits until the audience reports what the presenter does; returns the ms it took from `since`.
async function inSync(presenter, audience, since, timeout = 5000) {
  const want = await presenter.evaluate(() => window.texelPresent);
  await audience.waitForFunction((w) => {
    const a = window.texelPresent;
    return a?.following && a.lesson === w.lesson && a.step === w.step && a.link === w.link && a.blank === w.blank;
  }, want, { timeout, polling: 'raf' });
  return { ms: Date.now() - since, want };
}

// The laser dot: a share of bright red pixels around (x, y) of the audience's picture.
function redAround(png, x, y, radius) {
  let red = 0, all = 0;
  for (let row = Math.max(0, y - radius); row < Math.min(png.height, y + radius); row++) {
    for (let col = Math.max(0, x - radius); col < Math.min(png.width, x + radius); col++) {
      const i = 4 * (row * png.width + col);
      all++;
      if (png.data[i] > 200 && png.data[i + 1] < 80 && png.data[i + 2] < 80) red++;
    }
  }
  return all ? red / all : 0;
}

function dark(png) {
  let darkPixels = 0;
  for (let i = 0; i < png.data.length; i += 4) if (png.data[i] < 8 && png.data[i + 1] < 8 && png.data[i + 2] < 8) darkPixels++;
  return darkPixels / (png.width * png.height);
}

export async function checkPresenting(config, tools, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} presenting` };
  const context = await tools.launch(config, { viewport: { width: 1280, height: 800 } });
  try {
    const consoleErrors = [];
    const { page: presenter, status } = await tools.openApp(context, `${baseUrl}#scene=crate`, consoleErrors);
    const [x, y, width, height] = status.viewport;
    // A click gives the canvas the keyboard; P opens the audience window.
    await presenter.mouse.click(x + width / 2, y + height / 2);
    const popup = presenter.waitForEvent('popup', { timeout: 10_000 });
    await presenter.keyboard.press('p');
    const audience = await popup;
    audience.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`audience: ${m.text()}`); });
    audience.on('pageerror', (e) => consoleErrors.push(`audience uncaught: ${e.message}`));
    await audience.setViewportSize({ width: 1920, height: 1080 });
    await audience.waitForFunction(() => window.texelPresent?.following === true, null, { timeout: 120_000 });
    const started = await present(presenter);
    if (started?.view !== 'presenter') problems.push(`the first window is not the presenter's: ${JSON.stringify(started)}`);
    if (!/view=presenter/.test(presenter.url())) problems.push(`the presenter's address does not keep its view: ${presenter.url()}`);
    await presenter.waitForFunction(() => window.texelPresent?.audience?.[0] === 1920, null, { timeout: 10_000 })
      .catch(() => problems.push('the presenter does not know the audience window is 1920 wide'));

    // PageDown steps through the lecture: lesson 1's start, its try steps, lesson 2.
    const latencies = [], presenterMs = [];
    for (let press = 0; press < 4; press++) {
      const before = await present(presenter);
      const since = Date.now();
      await presenter.keyboard.press('PageDown');
      await presenter.waitForFunction((b) => window.texelPresent?.link !== b.link || window.texelPresent?.step !== b.step, before, { timeout: 5000, polling: 'raf' })
        .catch(() => problems.push(`PageDown ${press + 1} changed nothing in the presenter`));
      presenterMs.push(Date.now() - since);
      try {
        latencies.push((await inSync(presenter, audience, since)).ms);
      } catch {
        problems.push(`after PageDown ${press + 1} the audience did not follow: ${JSON.stringify(await present(audience))} vs ${JSON.stringify(await present(presenter))}`);
      }
    }
    // Key to the presenter's own frame, and key to the audience's (SwiftShader draws both pages on the same cores).
    summary.presenterMs = presenterMs;
    summary.syncMs = latencies;
    const here = await present(presenter);
    summary.lesson = `${here?.lesson} step ${here?.step}`;
    if (!here?.lesson) problems.push('PageDown opened no lesson');

    // 1, 0 and Enter: lesson 10 (minification).
    const jumped = Date.now();
    for (const key of ['1', '0', 'Enter']) await presenter.keyboard.press(key);
    await presenter.waitForFunction(() => window.texelPresent?.lesson === 'minification', null, { timeout: 5000 })
      .catch(() => problems.push('1, 0, Enter did not open lesson 10'));
    await inSync(presenter, audience, jumped).catch(() => problems.push('the audience did not follow to lesson 10'));

    // A camera drag in the presenter's picture reaches the audience (the link carries the camera).
    const [vx, vy, vw, vh] = await presenter.evaluate(() => window.texelLayout.viewport);
    const since = Date.now();
    await presenter.mouse.move(vx + vw / 2, vy + vh / 2);
    await presenter.mouse.down();
    await presenter.mouse.move(vx + vw / 2 + 60, vy + vh / 2 + 15, { steps: 6 });
    await presenter.mouse.up();
    // The drag's own time: each move waits for the presenter's frame.
    summary.dragMs = Date.now() - since;
    try {
      const { ms, want } = await inSync(presenter, audience, since);
      summary.cameraSyncMs = ms;
      if (!/camera/.test(want.link)) problems.push(`the drag did not move the camera: ${want.link}`);
      const camera = await audience.evaluate(() => window.texelPresent.camera);
      if (!camera) problems.push('the audience reports no camera');
    } catch {
      problems.push('the camera drag did not reach the audience');
    }

    // Screenshots of both views at 1920 x 1080 and 1280 x 800.
    for (const [w, h] of [[1920, 1080], [1280, 800]]) {
      await audience.setViewportSize({ width: w, height: h });
      await presenter.setViewportSize({ width: w, height: h });
      await audience.waitForFunction((ww) => window.texelPresent?.screen?.[0] === ww, w, { timeout: 10_000 }).catch(() => {});
      await presenter.waitForTimeout(600);
      fs.writeFileSync(path.join(tools.outDir, `present-audience-${w}x${h}-${config.name}.png`), await audience.screenshot());
      fs.writeFileSync(path.join(tools.outDir, `present-presenter-${w}x${h}-${config.name}.png`), await presenter.screenshot());
    }
    const caption = await audience.evaluate(() => window.texelPresent?.caption);
    summary.caption = caption;
    const lessonTitle = await audience.evaluate(() => document.title);
    if (!caption) problems.push(`the audience shows no caption (${lessonTitle})`);

    // The laser: the pointer over the small copy puts a red dot at the same place of the audience's picture.
    const copy = await presenter.evaluate(() => window.texelLayout?.controls?.presenterCopy);
    if (!copy) {
      problems.push('the presenter view reports no small copy');
    } else {
      const pictureHeight = copy[3] - Math.round(copy[3] * 0.16);
      await presenter.mouse.move(copy[0] + copy[2] * 0.25, copy[1] + pictureHeight * 0.5);
      await audience.waitForFunction(() => window.texelPresent?.laser != null, null, { timeout: 5000 })
        .catch(() => problems.push('pointing at the small copy shows no laser in the audience view'));
      const laser = (await present(audience))?.laser;
      summary.laser = laser?.map((v) => +v.toFixed(3));
      if (laser && (Math.abs(laser[0] - 0.25) > 0.03 || Math.abs(laser[1] - 0.5) > 0.03)) problems.push(`the laser is at ${laser}, not (0.25, 0.5)`);
      await audience.waitForTimeout(300);
      const shot = PNG.sync.read(await audience.screenshot());
      const screenPicture = shot.height - Math.round(shot.height * 0.16);
      const red = redAround(shot, Math.round(shot.width * 0.25), Math.round(screenPicture * 0.5), 12);
      summary.laserRed = +red.toFixed(2);
      if (red < 0.2) problems.push(`no red dot at the laser's place in the audience's picture (${(red * 100).toFixed(0)}% red)`);
      await presenter.mouse.move(vx + 5, vy + vh - 5);
    }

    // Holding L over the presenter's picture is the laser too (its picture is letterboxed about the viewport's centre).
    await presenter.keyboard.down('l');
    await presenter.mouse.move(vx + vw / 2, vy + vh / 2);
    await presenter.mouse.move(vx + vw / 2 + 1, vy + vh / 2);
    await audience.waitForFunction(() => {
      const l = window.texelPresent?.laser;
      return l && Math.abs(l[0] - 0.5) < 0.05 && Math.abs(l[1] - 0.5) < 0.05;
    }, null, { timeout: 5000 }).catch(async () => problems.push(`holding L over the picture's centre puts the laser at ${JSON.stringify((await present(audience))?.laser)}`));
    await presenter.keyboard.up('l');
    await presenter.mouse.move(vx + 5, vy + vh - 5);
    await audience.waitForFunction(() => window.texelPresent?.laser == null, null, { timeout: 5000 })
      .catch(() => problems.push('the laser stays after L is let go'));

    // F in the audience window: full screen (the browser allows it after a key there).
    await audience.keyboard.press('f');
    await audience.waitForFunction(() => document.fullscreenElement != null, null, { timeout: 5000 })
      .catch(() => problems.push('F in the audience window did not make it full screen'));
    await audience.keyboard.press('f');
    await audience.waitForFunction(() => document.fullscreenElement == null, null, { timeout: 5000 }).catch(() => {});

    // The presenter's language is the audience's: Korean words in the caption.
    const korean = await presenter.evaluate(() => window.texelLayout?.controls?.['language:ko']);
    if (korean) {
      await presenter.mouse.click(korean[0] + korean[2] / 2, korean[1] + korean[3] / 2);
      await audience.waitForFunction(() => /[\uac00-\ud7a3]/.test(window.texelPresent?.caption ?? ''), null, { timeout: 20_000 })
        .catch(() => problems.push('the audience caption did not follow the presenter into Korean'));
      await audience.waitForTimeout(1500);
      fs.writeFileSync(path.join(tools.outDir, `present-audience-ko-${config.name}.png`), await audience.screenshot());
      summary.koreanCaption = await audience.evaluate(() => window.texelPresent?.caption);
    } else {
      problems.push('the presenter reports no Korean language button');
    }

    // B blanks the audience view; B again brings the picture back.
    await presenter.keyboard.press('b');
    await audience.waitForFunction(() => window.texelPresent?.blank === true, null, { timeout: 5000 })
      .catch(() => problems.push('B did not blank the audience view'));
    await audience.waitForTimeout(300);
    const blankShot = PNG.sync.read(await audience.screenshot());
    summary.blankDark = +dark(blankShot).toFixed(3);
    if (dark(blankShot) < 0.95) problems.push(`the blanked audience view is only ${(dark(blankShot) * 100).toFixed(0)}% black`);
    await presenter.keyboard.press('b');
    await audience.waitForFunction(() => window.texelPresent?.blank === false, null, { timeout: 5000 })
      .catch(() => problems.push('B again did not bring the picture back'));

    // A key in the audience window moves the presenter (the remote works with the focus there too).
    const before = await present(presenter);
    await audience.mouse.click(960, 300);
    await audience.keyboard.press('PageDown');
    await presenter.waitForFunction((b) => window.texelPresent?.link !== b.link || window.texelPresent?.step !== b.step, before, { timeout: 5000 })
      .catch(() => problems.push('PageDown in the audience window did not move the presenter'));
    await inSync(presenter, audience, Date.now()).catch(() => problems.push('the audience did not follow its own PageDown'));

    // A reload of the audience page resumes in sync.
    await audience.reload();
    await audience.waitForFunction(() => window.texelPresent?.following === true, null, { timeout: 120_000 })
      .catch(() => problems.push('the reloaded audience page does not follow the presenter'));
    await inSync(presenter, audience, Date.now(), 10_000).catch(() => problems.push('after a reload the audience is not where the presenter is'));
    // A reload of the presenter's page presents again (its address keeps the view) and the pair is in sync.
    await presenter.waitForTimeout(2600);
    await presenter.reload();
    await presenter.waitForFunction(() => window.texelPresent?.view === 'presenter', null, { timeout: 120_000 })
      .catch(() => problems.push('the reloaded presenter page is not presenting'));
    const audienceWidth = await audience.evaluate(() => window.texelPresent?.screen?.[0]);
    await presenter.waitForFunction((w) => window.texelPresent?.audience?.[0] === w, audienceWidth, { timeout: 10_000 })
      .catch(() => problems.push('the reloaded presenter does not know the audience window\'s size'));
    await inSync(presenter, audience, Date.now(), 10_000).catch(() => problems.push('after the presenter\'s reload the pair is not in sync'));
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await audience.close();
    await presenter.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}
