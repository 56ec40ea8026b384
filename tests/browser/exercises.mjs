// The exercises as a student does them in the browser (run.mjs calls this
// once per backend): a link opens exercise 9.5, an answer typed into its
// field reaches the model, Check gives a verdict naming what is still
// missing, the work survives a reload, and Show solution passes.
//
// The app reports the exercise as `window.texelExercise` ({ id, work,
// verdict }) and its controls in `window.texelLayout.controls`.

import { loseGpu, trackGpu } from './product.mjs';

const exercise = (page) => page.evaluate(() => window.texelExercise ?? null);

// Presses control `name`, scrolling the side panel to it as a user would
// (the app reports only the controls in view): down first, then up.
async function press(page, name) {
  const [x, y, width, height] = await find(page, name);
  await page.mouse.click(x + width / 2, y + height / 2);
}

// The rectangle of control `name`, scrolled into view.
async function find(page, name) {
  for (let tries = 0; tries < 40; tries++) {
    const rect = await page.evaluate((n) => window.texelLayout?.controls?.[n], name);
    if (rect && rect[3] >= 8) return rect;
    const settings = await page.evaluate(() => window.texelLayout?.settings);
    if (!settings) break;
    await page.mouse.move(settings[0] + settings[2] / 2, settings[1] + settings[3] / 2);
    await page.mouse.wheel(0, tries < 20 ? 150 : -150);
    await page.waitForTimeout(250);
  }
  throw new Error(`the app reports no control "${name}", even scrolled to`);
}

export async function checkExercise(config, tools, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} exercise 9.5` };
  const context = await tools.launch(config, {});
  try {
    const consoleErrors = [];
    const { page } = await tools.openApp(context, `${baseUrl}#exercise=surface-maths`, consoleErrors);
    await page.waitForFunction(() => window.texelExercise?.id === 'surface-maths', null, { timeout: 10_000 })
      .catch(() => problems.push('the link did not open exercise 9.5'));
    // Type s as a student would.
    await press(page, 'answer:s');
    await page.keyboard.type('0.5');
    await page.waitForFunction(() => window.texelExercise?.work?.s === 0.5, null, { timeout: 5000 })
      .catch(() => problems.push('typing 0.5 into s did not reach the exercise'));
    await press(page, 'exerciseCheck');
    await page.waitForFunction(() => window.texelExercise?.verdict != null, null, { timeout: 5000 })
      .catch(() => problems.push('Check gave no verdict'));
    const checked = await exercise(page);
    summary.findings = checked?.verdict?.findings?.length;
    if (checked?.verdict?.passed !== false) problems.push('an unfinished exercise passed');
    if (!checked?.verdict?.findings?.some((f) => f.what === 't')) problems.push('the verdict does not name the missing t');
    // The work survives a reload (the app saves every 2 s).
    await page.waitForTimeout(2600);
    await page.reload();
    await page.waitForFunction(() => window.texelStatus?.firstFrameMs !== undefined, null, { timeout: 120_000 });
    await page.waitForFunction(() => window.texelExercise?.work?.s === 0.5, null, { timeout: 10_000 })
      .catch(() => problems.push('after a reload the typed answer is gone'));
    await press(page, 'exerciseSolution');
    await page.waitForFunction(() => window.texelExercise?.verdict?.passed === true, null, { timeout: 5000 })
      .catch(() => problems.push('Show solution did not pass'));
    summary.link = (await page.evaluate(() => window.texelLink ?? '')).slice(0, 80);
    if (!/exercise=surface-maths/.test(summary.link)) problems.push(`the link does not carry the exercise: ${summary.link}`);
    const shownLink = await page.evaluate(() => window.texelLink ?? '');
    if (!/solution=shown/.test(shownLink)) problems.push(`the link does not say the solution was shown: ${shownLink}`);
    // A student id, typed and Enter: the student's own problem, carried by the link.
    await press(page, 'exerciseStudent');
    await page.keyboard.type('2024-0001');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.texelExercise?.student === '2024-0001', null, { timeout: 5000 })
      .catch(() => problems.push('the typed student id did not reach the exercise'));
    const ownLink = await page.evaluate(() => window.texelLink ?? '');
    if (!/student=2024-0001/.test(ownLink)) problems.push(`the link does not carry the student id: ${ownLink}`);
    summary.studentAttempt = (await exercise(page))?.work?.attempt;
    // A reload keeps the id and that the solution was shown (a reload must not wipe the record).
    await page.waitForTimeout(2600);
    await page.reload();
    await page.waitForFunction(() => window.texelStatus?.firstFrameMs !== undefined, null, { timeout: 120_000 });
    await page.waitForFunction(() => window.texelExercise?.student === '2024-0001', null, { timeout: 10_000 })
      .catch(() => problems.push('after a reload the student id is gone'));
    if ((await exercise(page))?.solutionShown !== true) problems.push('after a reload the solution is no longer recorded as shown');
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}

// The solution of exercise 9.3, typed as a student types it.
const FIREBALL = [
  'fn exercise_colour(uv: vec2<f32>, time: f32) -> vec4<f32> {',
  '    let fire = textureSample(flare_map, layer_sampler, uv);',
  '    let mask = textureSample(flare_alpha_map, layer_sampler, uv);',
  '    return fire * mask;',
  '}',
];

// Replaces the editor's code with `lines`, typed.
async function typeCode(page, lines) {
  await press(page, 'exerciseCode');
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Delete');
  for (const [i, line] of lines.entries()) {
    await page.keyboard.type(line);
    if (i + 1 < lines.length) await page.keyboard.press('Enter');
  }
}

// A shader exercise end to end: the link opens 9.3 with its code, a syntax
// error is shown at its line while the Crate keeps drawing, the typed
// solution compiles and Check passes by picture, the code survives a reload.
export async function checkShaderExercise(config, tools, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} exercise 9.3` };
  const context = await tools.launch(config, {});
  try {
    const consoleErrors = [];
    const { page } = await tools.openApp(context, `${baseUrl}#exercise=fireball`, consoleErrors);
    await page.waitForFunction(() => window.texelExercise?.code?.ok === true, null, { timeout: 20_000 })
      .catch(() => problems.push('the link did not open exercise 9.3 with code that compiles'));
    // The frame count, to see that the Crate keeps drawing.
    await page.evaluate(() => { window.texelBench = {}; });
    // A line without its semicolon: the error is at line 4.
    await typeCode(page, [FIREBALL[0], FIREBALL[1], FIREBALL[2], '    return fire * mask', '}']);
    await page.waitForFunction(() => window.texelExercise?.code?.ok === false, null, { timeout: 10_000 })
      .catch(() => problems.push('code with a syntax error was not reported as failing'));
    const broken = await exercise(page);
    summary.errorLine = broken?.code?.line;
    if (broken?.code?.line !== 5) problems.push(`the syntax error is placed at line ${broken?.code?.line}, not 5 (where the } is)`);
    const framesBefore = await page.evaluate(() => window.texelBench?.frames ?? 0);
    await page.waitForTimeout(1500);
    const framesAfter = await page.evaluate(() => window.texelBench?.frames ?? 0);
    summary.framesWhileBroken = framesAfter - framesBefore;
    if (framesAfter <= framesBefore) problems.push('the Crate stopped drawing while the code did not compile');
    // The solution, typed: it compiles, and Check passes by picture.
    await typeCode(page, FIREBALL);
    await page.waitForFunction(() => window.texelExercise?.code?.ok === true
      && window.texelExercise?.work !== undefined, null, { timeout: 10_000 })
      .catch(() => problems.push('the typed solution does not compile'));
    await page.waitForTimeout(600);
    const started = Date.now();
    await press(page, 'exerciseCheck');
    await page.waitForFunction(() => window.texelExercise?.verdict != null && !window.texelExercise?.checking, null,
      { timeout: 90_000 }).catch(() => problems.push('Check gave no verdict'));
    summary.checkMs = Date.now() - started;
    const checked = await exercise(page);
    if (checked?.verdict?.passed !== true) {
      problems.push(`the typed solution fails: ${JSON.stringify(checked?.verdict?.findings ?? null).slice(0, 300)}`);
    }
    // The code survives a reload (the app saves every 2 s).
    await page.waitForTimeout(2600);
    await page.reload();
    await page.waitForFunction(() => window.texelStatus?.firstFrameMs !== undefined, null, { timeout: 120_000 });
    await page.waitForFunction(() => window.texelExercise?.id === 'fireball' && window.texelExercise?.code?.ok === true,
      null, { timeout: 20_000 }).catch(() => problems.push('after a reload the exercise or its code is gone'));
    const link = decodeURIComponent(await page.evaluate(() => window.texelLink ?? ''));
    summary.linkLength = link.length;
    if (!/exercise=fireball/.test(link) || !/fire \* mask/.test(link)) {
      problems.push(`the link does not carry the exercise and its code: ${link.slice(0, 200)}`);
    }
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}

// Exercise 9.1: the link opens it with its target picture beside the
// Crate; the book's Crate does not match the target; the solution does.
export async function checkTargetExercise(config, tools, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} exercise 9.1` };
  const context = await tools.launch(config, {});
  try {
    const consoleErrors = [];
    const { page } = await tools.openApp(context, `${baseUrl}#exercise=address-modes`, consoleErrors);
    await page.waitForFunction(() => window.texelExercise?.id === 'address-modes', null, { timeout: 10_000 })
      .catch(() => problems.push('the link did not open exercise 9.1'));
    // The target picture comes once the GPU has drawn it; it may be below the panel's fold (scrolled to, as a user would).
    let target = false;
    for (const deadline = Date.now() + 40_000; !target && Date.now() < deadline;) {
      target = await find(page, 'exerciseTarget').then(() => true, () => false);
      if (!target) await page.waitForTimeout(1000);
    }
    if (!target) problems.push('no target picture is shown');
    // Back to the panel's top: the buttons below are found by scrolling down again.
    const settings = await page.evaluate(() => window.texelLayout?.settings);
    if (settings) {
      await page.mouse.move(settings[0] + settings[2] / 2, settings[1] + settings[3] / 2);
      await page.mouse.wheel(0, -5000);
      await page.waitForTimeout(300);
    }
    const checkAndWait = async () => {
      await press(page, 'exerciseCheck');
      await page.waitForFunction(() => window.texelExercise?.verdict != null && !window.texelExercise?.checking, null,
        { timeout: 60_000 }).catch(() => problems.push('Check gave no verdict'));
      return exercise(page);
    };
    const start = await checkAndWait();
    if (start?.verdict?.passed !== false) problems.push('the book\'s Crate matches the first target');
    summary.startFindings = start?.verdict?.findings?.map((f) => f.given).join(', ');
    const difference = await page.evaluate(() => Boolean(window.texelLayout?.controls?.exerciseDifference));
    summary.difference = difference;
    await press(page, 'exerciseSolution');
    await page.waitForFunction(() => window.texelExercise?.verdict?.passed === true, null, { timeout: 60_000 })
      .catch(() => problems.push('Show solution did not pass the target'));
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}

// Exercise 9.2: the link opens it on the coloured chain with λ shown as it
// changes; the book's camera does not sample the target; the solution does
// for this window's own size.
export async function checkMipExercise(config, tools, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} exercise 9.2` };
  const context = await tools.launch(config, {});
  try {
    const consoleErrors = [];
    const { page } = await tools.openApp(context, `${baseUrl}#exercise=mip-levels`, consoleErrors);
    await page.waitForFunction(() => window.texelExercise?.id === 'mip-levels', null, { timeout: 10_000 })
      .catch(() => problems.push('the link did not open exercise 9.2'));
    await find(page, 'exerciseReadout').catch(() => problems.push('λ is not shown'));
    const sized = await exercise(page);
    summary.work = sized?.work;
    if (!(sized?.work?.height > 0) || sized?.work?.height === 720 && sized?.work?.width === 1280) {
      summary.note = 'the work has the default size';
    }
    await press(page, 'exerciseCheck');
    await page.waitForFunction(() => window.texelExercise?.verdict != null, null, { timeout: 5000 })
      .catch(() => problems.push('Check gave no verdict'));
    if ((await exercise(page))?.verdict?.passed !== false) problems.push('the book\'s camera passes');
    await press(page, 'exerciseSolution');
    await page.waitForFunction(() => window.texelExercise?.verdict?.passed === true, null, { timeout: 5000 })
      .catch(async () => problems.push(`Show solution did not pass: ${JSON.stringify((await exercise(page))?.verdict)}`));
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}

// A device lost while a shader exercise's code runs: the app starts again
// with the code kept in the editor (the work's `held`), not drawn; Run
// draws it again.
export async function checkShaderDeviceLoss(config, tools, baseUrl) {
  const problems = [];
  const summary = { config: `${config.name} exercise 9.3 device loss` };
  const context = await tools.launch(config, {});
  await trackGpu(context);
  try {
    const consoleErrors = [];
    const { page } = await tools.openApp(context, `${baseUrl}#exercise=fireball`, consoleErrors);
    await page.waitForFunction(() => window.texelExercise?.code?.ok === true, null, { timeout: 20_000 })
      .catch(() => problems.push('the link did not open exercise 9.3 with its code'));
    summary.how = await loseGpu(page);
    await page.waitForFunction(() => window.texelStatus?.recovered === true, null, { timeout: 60_000 })
      .catch(() => problems.push('the app did not start again'));
    await page.waitForFunction(() => typeof window.texelExercise?.work?.held === 'string', null, { timeout: 20_000 })
      .catch(() => problems.push('the code was not held back after the loss'));
    const held = await exercise(page);
    if (!/fn exercise_colour/.test(held?.work?.held ?? '')) problems.push('the held code is not the student\'s');
    if (held?.code) problems.push('the held code is drawn');
    await press(page, 'exerciseRun');
    await page.waitForFunction(() => window.texelExercise?.code?.ok === true && window.texelExercise?.work?.held == null,
      null, { timeout: 20_000 }).catch(() => problems.push('Run did not draw the code again'));
    await page.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}
