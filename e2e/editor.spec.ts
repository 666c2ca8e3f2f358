// The in-page editor: edits compile as you type, errors are marked at the right line of the right
// file, edits survive a reload, revert restores the shipped file, and share links carry the code.
import { captureCanvas, expect, expectRendered, meanAbsDiff, openLab, test, typeAtEndOfLine, version, waitForLab } from './fixtures';

test.use({ viewport: { width: 1400, height: 800 } });
const QUERY = 'technique=triplanar&t=2&size=320x180';

test('typing compiles (debounced), marks errors at their line, and Ctrl+Enter compiles at once', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY);
  await expect(page.locator('#editor')).toBeVisible();
  await expect(page.locator('#editor .tab.active')).toContainText('triplanar.glsl');
  const v0 = await version(page);
  const before = await captureCanvas(page);
  const line = await page.locator('#editor .cm-line').evaluateAll((ls) => ls.findIndex((l) => l.textContent?.trim().startsWith('fragColor = ')) + 1);
  expect(line).toBeGreaterThan(0);
  await typeAtEndOfLine(page, line, ' fragColor.rgb = fragColor.bgr;');
  await expect.poll(() => version(page)).toBeGreaterThan(v0);
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(before, await captureCanvas(page))).toBeGreaterThan(1);
  expect(await page.evaluate(() => window.lab?.state().time)).toBe(2); // time not reset

  // an error: marked in the editor at that line, listed in the overlay, last good program stays
  const good = await captureCanvas(page);
  await typeAtEndOfLine(page, line, ' nope;');
  await page.keyboard.press('Control+Enter');
  await expect(page.locator('#errors')).toContainText(`techniques/triplanar.glsl:${line}`);
  await expect(page.locator('#editor .cm-lintRange-error')).toHaveCount(1);
  const marked = await page.locator('#editor .cm-line').evaluateAll((ls) => ls.findIndex((l) => l.querySelector('.cm-lintRange-error')) + 1);
  expect(marked).toBe(line);
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(good, await captureCanvas(page))).toBe(0);
  for (let i = 0; i < ' nope;'.length; i++) await page.keyboard.press('Backspace');
  await page.keyboard.press('Control+Enter');
  await expect(page.locator('#errors')).toBeHidden();

  // completion speaks GLSL ES 3.00 (WebGL2's), not desktop GLSL 1.x
  await page.keyboard.type(' textur');
  const offered = page.locator('.cm-tooltip-autocomplete li');
  await expect(offered.first()).toBeVisible();
  const names = await offered.allTextContents();
  for (const w of ['texture', 'textureGrad', 'textureLod']) expect(names, w).toContain(w);
  for (const w of ['texture2D', 'texture2DLod', 'textureCube']) expect(names, w).not.toContain(w);
  await page.keyboard.press('Escape');
  expect(consoleErrors).toEqual([]);
});

test('edits survive a reload, are marked, and "revert to file" restores the shipped version', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY);
  const shipped = await captureCanvas(page);
  const line = await page.locator('#editor .cm-line').evaluateAll((ls) => ls.findIndex((l) => l.textContent?.trim().startsWith('fragColor = ')) + 1);
  const v0 = await version(page);
  await typeAtEndOfLine(page, line, ' fragColor.rgb *= 0.5;');
  await expect.poll(() => version(page)).toBeGreaterThan(v0);
  await page.evaluate(() => window.lab?.set({}));
  const edited = await captureCanvas(page);
  expect(meanAbsDiff(shipped, edited)).toBeGreaterThan(5);

  await page.reload();
  await waitForLab(page);
  await expect(page.locator('#editor .tab.active')).toContainText('●');
  await expect(page.locator('#editor .cm-content')).toContainText('fragColor.rgb *= 0.5;');
  expect(meanAbsDiff(edited, await captureCanvas(page))).toBe(0);

  await page.getByRole('button', { name: 'revert to file' }).click();
  await expect(page.locator('#editor .tab.active')).not.toContainText('●');
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(shipped, await captureCanvas(page))).toBe(0);
  await page.reload();
  await waitForLab(page);
  expect(meanAbsDiff(shipped, await captureCanvas(page))).toBe(0);
  expect(consoleErrors).toEqual([]);
});

test('a library file opens in its own tab and its edits apply', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY);
  // tabs: the technique, then the files it includes itself (in its order), then deeper ones, dimmed
  const tabs = await page.locator('#editor .tab').evaluateAll((ts) => ts.map((t) => ({ path: (t as HTMLElement).dataset.path, deep: t.classList.contains('deep') })));
  expect(tabs.slice(0, 5)).toEqual([
    { path: 'techniques/triplanar.glsl', deep: false },
    { path: 'lib/scene/footprint.glsl', deep: false },
    { path: 'lib/sample/triplanar.glsl', deep: false },
    { path: 'lib/sample/triplanar-normal.glsl', deep: false },
    { path: 'lib/debug/scene-color-normal.glsl', deep: false },
  ]);
  expect(tabs.length).toBeGreaterThan(6);
  expect(tabs.slice(5).every((t) => t.deep)).toBe(true);
  await page.locator('#editor .tab', { hasText: 'sample/triplanar.glsl' }).click();
  await expect(page.locator('#editor .bar .path')).toHaveText('lib/sample/triplanar.glsl');
  const before = await captureCanvas(page);
  const v0 = await version(page);
  // the weights the blend uses (not the g_weights read-out, which the shaded program compiles out)
  const line = await page.locator('#editor .cm-line').evaluateAll((ls) => ls.findIndex((l) => l.textContent?.includes('vec3 w = sampleTriplanarWeights(n, k);')) + 1);
  await typeAtEndOfLine(page, line, ' w = vec3(1.0, 0.0, 0.0);');
  await expect.poll(() => version(page)).toBeGreaterThan(v0);
  await page.evaluate(() => window.lab?.set({}));
  expect(meanAbsDiff(before, await captureCanvas(page))).toBeGreaterThan(1);
  await expect(page.locator('#editor .tab', { hasText: 'sample/triplanar.glsl' })).toContainText('●');
  // an error in the library file: its tab is marked, and the error's file:line in the list opens it there
  await typeAtEndOfLine(page, line, ' oops;');
  await expect(page.locator('#errors')).toContainText(`lib/sample/triplanar.glsl:${line}`);
  await expect(page.locator('#editor .tab.broken')).toHaveCount(1);
  await expect(page.locator('#editor .tab.broken')).toContainText('sample/triplanar.glsl');
  await page.locator('#editor .tab', { hasText: 'techniques/triplanar.glsl' }).click();
  await expect(page.locator('#editor .bar .path')).toHaveText('techniques/triplanar.glsl');
  await page.locator('#errors button.where').first().click();
  await expect(page.locator('#editor .bar .path')).toHaveText('lib/sample/triplanar.glsl');
  await expect(page.locator('#editor .cm-activeLine')).toContainText('oops');
  await page.keyboard.press('Control+z'); // the cursor is in the editor: undo the error
  await expect(page.locator('#errors')).toBeHidden();
  await expect(page.locator('#editor .tab.broken')).toHaveCount(0);
  expect(consoleErrors).toEqual([]);
});

test('a share link carries technique, parameters, time and the edited code', async ({ page, browser, consoleErrors }) => {
  await openLab(page, QUERY);
  await page.evaluate(() => window.lab?.set({ params: { k: 3, yaw: 70 }, time: 5 }));
  const line = await page.locator('#editor .cm-line').evaluateAll((ls) => ls.findIndex((l) => l.textContent?.trim().startsWith('fragColor = ')) + 1);
  const v0 = await version(page);
  await typeAtEndOfLine(page, line, ' fragColor.rgb = fragColor.gbr;');
  await expect.poll(() => version(page)).toBeGreaterThan(v0);
  await page.evaluate(() => window.lab?.set({}));
  const image = await captureCanvas(page);
  const state = await page.evaluate(() => window.lab?.state());
  const url = await page.evaluate(() => window.lab?.shareLink() ?? '');
  expect(url).toMatch(/#src=/);

  const fresh = await browser.newContext({ viewport: { width: 1400, height: 800 } }); // empty storage
  const other = await fresh.newPage();
  await other.goto(url);
  await waitForLab(other);
  expect(await other.evaluate(() => window.lab?.state())).toEqual(state);
  expect(meanAbsDiff(image, await captureCanvas(other))).toBe(0);
  await expectRendered(other);
  await fresh.close();

  // a damaged link: a clear message, the shipped shaders run
  const broken = await browser.newContext();
  const b = await broken.newPage();
  await b.goto(`${url.split('#')[0]}#src=AAAAbroken`);
  await waitForLab(b);
  await expect(b.locator('#warnings')).toContainText('damaged');
  await expect(b.locator('#warnings')).toContainText('Showing the shipped shaders.');
  await expectRendered(b);
  // the same damaged link in a browser with its own edit: the message says that edit runs
  await b.evaluate(() => window.lab?.edit('techniques/triplanar.glsl', `${window.lab?.source() ?? ''}\n// my edit`));
  await b.reload();
  await waitForLab(b);
  await expect(b.locator('#warnings')).toContainText("Showing this browser's own edits (techniques/triplanar.glsl)");
  await broken.close();
  expect(consoleErrors).toEqual([]);
});

test('with the editor open the picture keeps its room, however long the code lines are', async ({ page, consoleErrors }) => {
  // long comment lines once widened the editor to its content and squeezed the canvas to a sliver
  for (const [width, height] of [[1400, 800], [1200, 700]] as const) {
    await page.setViewportSize({ width, height });
    await openLab(page, 'technique=tiling-voronoi&t=2');
    await expect(page.locator('#editor')).toBeVisible();
    const box = async (sel: string) => (await page.locator(sel).boundingBox()) ?? { x: 0, y: 0, width: 0, height: 0 };
    const editor = await box('#editor');
    const canvas = await box('#view');
    const panel = await box('#panel');
    // below 1600 px the editor sits under the canvas: its lines never push into the panel or the picture
    expect(editor.x + editor.width, `editor at ${width}px`).toBeLessThanOrEqual(panel.x + 1);
    expect(editor.y, `editor under the canvas at ${width}px`).toBeGreaterThanOrEqual(canvas.y + canvas.height - 1);
    expect(canvas.width * canvas.height, `canvas larger than the editor at ${width}px`).toBeGreaterThan(editor.width * editor.height);
    expect(canvas.width, `canvas at ${width}px`).toBeGreaterThan(0.6 * width);
    expect(await page.evaluate(() => window.lab?.state().size.width)).toBe(Math.round(canvas.width));
  }
  expect(consoleErrors).toEqual([]);
});

test('switching tabs keeps a file\'s undo history', async ({ page, consoleErrors }) => {
  await openLab(page, QUERY);
  const line = await page.locator('#editor .cm-line').evaluateAll((ls) => ls.findIndex((l) => l.textContent?.trim().startsWith('fragColor = ')) + 1);
  await typeAtEndOfLine(page, line, ' // undo me');
  await page.locator('#editor .tab[data-path="lib/scene/footprint.glsl"]').click();
  await page.locator('#editor .tab[data-path="techniques/triplanar.glsl"]').click();
  await page.locator('#editor .cm-line').nth(0).click();
  await page.keyboard.press('Control+z');
  await expect(page.locator('#editor .cm-line').nth(line - 1)).not.toContainText('undo me');
  expect(consoleErrors).toEqual([]);
});
