// The exercises as a student does them in the browser (run.mjs calls this
// once per backend): a link opens exercise 9.5, an answer typed into its
// field reaches the model, Check gives a verdict naming what is still
// missing, the work survives a reload, and Show solution passes.
//
// The app reports the exercise as `window.texelExercise` ({ id, work,
// verdict }) and its controls in `window.texelLayout.controls`.

const exercise = (page) => page.evaluate(() => window.texelExercise ?? null);

// Presses control `name`, scrolling the side panel down to it as a user
// would (the app reports only the controls in view).
async function press(page, name) {
  for (let tries = 0; tries < 25; tries++) {
    const rect = await page.evaluate((n) => window.texelLayout?.controls?.[n], name);
    if (rect && rect[3] >= 8) {
      const [x, y, width, height] = rect;
      await page.mouse.click(x + width / 2, y + height / 2);
      return;
    }
    const settings = await page.evaluate(() => window.texelLayout?.settings);
    if (!settings) break;
    await page.mouse.move(settings[0] + settings[2] / 2, settings[1] + settings[3] / 2);
    await page.mouse.wheel(0, 150);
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
    if (consoleErrors.length) problems.push(`console errors: ${consoleErrors.join(' | ')}`);
    await page.close();
  } finally {
    await context.close();
  }
  return { ok: problems.length === 0, summary, problems };
}
