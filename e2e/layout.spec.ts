// Layout: the canvas keeps its aspect at the largest size its column allows and is the largest
// thing on the page, from a 1920x1080 desktop to a 390x844 phone (there: first, full width); the
// overlays (status line, A/B labels, warnings, legend, error list, measure table, toast) never cover
// each other and stay inside the canvas column, at every size and after resizing between them.
import type { Browser, Page } from '@playwright/test';
import { collectConsoleErrors, expect, expectRendered, test, waitForLab } from './fixtures';

const WINDOWS = [
  [1920, 1080],
  [1400, 860],
  [1200, 800],
  [800, 600],
  [390, 844],
] as const;

type Box = { x: number; y: number; width: number; height: number };

/** A fresh context (no stored editor preference), the page at `query`, first frame drawn; close() fails on its console errors. */
async function open(browser: Browser, width: number, height: number, query: string): Promise<{ page: Page; close: () => Promise<void> }> {
  const ctx = await browser.newContext({ viewport: { width, height }, permissions: ['clipboard-read', 'clipboard-write'] });
  const page = await ctx.newPage();
  const errors = collectConsoleErrors(page);
  await page.goto(`/?${query}`);
  await waitForLab(page);
  return {
    page,
    close: async () => {
      await ctx.close();
      expect(errors, 'console errors of the page').toEqual([]);
    },
  };
}

const boxOf = (page: Page, sel: string): Promise<Box | null> =>
  page.evaluate((s) => {
    const el = document.querySelector(s);
    if (!el || (el as HTMLElement).hidden) return null;
    const r = el.getBoundingClientRect();
    return r.width * r.height > 0 ? { x: r.x, y: r.y, width: r.width, height: r.height } : null;
  }, sel);

/** The part of a box inside the window (a page that scrolls has elements below the fold). */
const visibleArea = (b: Box | null, w: number, h: number): number =>
  !b ? 0 : Math.max(0, Math.min(b.x + b.width, w) - Math.max(b.x, 0)) * Math.max(0, Math.min(b.y + b.height, h) - Math.max(b.y, 0));

for (const [w, h] of WINDOWS) {
  test(`at ${w}x${h} the canvas is 16:9, as large as its column allows, and the largest element`, async ({ browser, consoleErrors }) => {
    const { page, close } = await open(browser, w, h, 'technique=triplanar&t=2');
    const canvas = await boxOf(page, '#view');
    const column = await boxOf(page, '#viewport');
    if (!canvas || !column) throw new Error('no canvas');
    expect(canvas.width / canvas.height, 'aspect').toBeCloseTo(16 / 9, 2);
    const fills = Math.abs(canvas.width - column.width) < 1.5 || Math.abs(canvas.height - column.height) < 1.5;
    expect(fills, `canvas ${canvas.width}x${canvas.height} fills its column ${column.width}x${column.height} in one direction`).toBe(true);
    const area = visibleArea(canvas, w, h);
    for (const sel of ['#editor', '#panel']) expect(area, `canvas against ${sel}`).toBeGreaterThan(visibleArea(await boxOf(page, sel), w, h));
    if (w < 600) {
      expect(canvas.width, 'phone: full width').toBeGreaterThanOrEqual(0.9 * w);
      expect(canvas.y, 'phone: canvas first').toBeLessThan(1);
      // with the code editor opened too: the canvas still leads, the editor follows it
      if (await page.locator('#editor').isHidden()) await page.locator('#panel .lil-title').first().click();
      if (await page.locator('#editor').isHidden()) await page.locator('#panel').getByRole('button', { name: 'show / hide code editor', exact: true }).click();
      await expect(page.locator('#editor')).toBeVisible();
      await page.evaluate(() => window.scrollTo(0, 0)); // the click scrolled down to the panel
      const [cv, ed] = [await boxOf(page, '#view'), await boxOf(page, '#editor')];
      expect([cv?.y, (ed?.y ?? 0) >= (cv?.y ?? 0) + (cv?.height ?? 0) - 1], 'phone, editor open: canvas first, the editor below it').toEqual([0, true]);
    }
    if (w >= 1200) await expect(page.locator('#editor')).toBeVisible(); // open by default there, and still the canvas leads
    const size = await page.evaluate(() => window.lab?.state().size);
    expect(Math.abs((size?.width ?? 0) - canvas.width), 'drawing buffer follows the CSS size').toBeLessThanOrEqual(1);
    expect(Math.abs((size?.height ?? 0) - canvas.height)).toBeLessThanOrEqual(1);
    await expectRendered(page);
    await close();
    expect(consoleErrors).toEqual([]);
  });
}

test('aspect=4:3, 1:1 and fill shape the canvas as chosen; size=WxH keeps 1:1 pixels', async ({ browser, consoleErrors }) => {
  const { page, close } = await open(browser, 1400, 860, 'technique=triplanar&t=2&aspect=4:3');
  const ratio = async () => {
    const b = await boxOf(page, '#view');
    return (b?.width ?? 0) / (b?.height ?? 1);
  };
  expect(await ratio()).toBeCloseTo(4 / 3, 2);
  await page.evaluate(() => window.lab?.set({ params: { aspect: '1:1' } }));
  await expect.poll(ratio).toBeCloseTo(1, 2);
  await page.evaluate(() => window.lab?.set({ params: { aspect: 'fill' } }));
  await expect.poll(async () => JSON.stringify(await boxOf(page, '#view'))).toBe(JSON.stringify(await boxOf(page, '#viewport')));
  await expect(page).toHaveURL(/aspect=fill/);
  await page.goto('/?technique=triplanar&t=2&size=320x180');
  await waitForLab(page);
  const fixed = await boxOf(page, '#view');
  expect([fixed?.width, fixed?.height]).toEqual([320, 180]);
  await expectRendered(page);
  await close();
  expect(consoleErrors).toEqual([]);
});

/** Boxes of several elements read in one go (the toast is gone after a few seconds). */
const boxesOf = (page: Page, sels: readonly string[]): Promise<(Box | null)[]> =>
  page.evaluate((ss) => ss.map((s) => {
    const el = document.querySelector(s);
    if (!el || (el as HTMLElement).hidden || el.closest('[hidden]')) return null;
    const r = el.getBoundingClientRect();
    return r.width * r.height > 0 ? { x: r.x, y: r.y, width: r.width, height: r.height } : null;
  }), sels);

const intersect = (a: Box, b: Box): boolean => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

/** Two animation frames: the resize, the layout and the observers that follow it have all run. */
const settle = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

const OVERLAYS = ['#hud', '#ab-labels .ab-label.a', '#ab-labels .ab-label.b', '#warnings', '#legend', '#errors', '#measure', '#toast'] as const;

// Measured once on the phone (its small canvas measures in seconds on SwiftShader), then the same
// page is resized to each window: the overlays must reflow, not only start out right.
test('at 390x844, 1920x1080, 1400x860, 1200x800 and 800x600 the status line, the A/B labels, a warning, a legend, a compile error, the measure table and a toast never overlap and stay in the canvas column', async ({ browser, consoleErrors }) => {
  test.setTimeout(300_000);
  const { page, close } = await open(browser, 390, 844, 'technique=triplanar&t=2&view=mip&samples=1&nonsense=1');
  await expect(page.locator('#warnings')).toBeVisible();
  await expect(page.locator('#legend')).toBeVisible();
  await page.locator('#panel .lil-title').first().click(); // the panel starts folded on a phone
  await page.locator('#panel').getByRole('button', { name: 'Measure', exact: true }).click();
  await expect(page.locator('#measure table')).toBeVisible({ timeout: 200_000 });
  // then a compile error (measuring refuses to run with one; its table stays) and a comparison
  await page.evaluate(() => window.lab?.edit('techniques/triplanar.glsl', 'void mainImage(out vec4 c, in vec2 p) { c = vec4(undefinedThing); }'));
  await expect(page.locator('#errors')).toBeVisible();
  await page.evaluate(() => window.lab?.set({ compare: 'biplanar', split: 0.35 }));
  const order = [WINDOWS[4], ...WINDOWS.slice(0, 4)];
  for (const [w, h] of order) {
    const at = `${w}x${h}`;
    await page.setViewportSize({ width: w, height: h });
    await page.waitForFunction((width) => window.innerWidth === width, w);
    // the editor as a fresh page at this size has it: open from 1200 px up
    if ((await page.locator('#editor').isHidden()) === w >= 1200) await page.locator('#panel').getByRole('button', { name: 'show / hide code editor', exact: true }).click();
    await settle(page);
    // the canvas reflowed too: 16:9, filling its column one way; on the phone first and full width
    await page.evaluate(() => window.scrollTo(0, 0));
    const [col, cv] = await boxesOf(page, ['#viewport', '#view']);
    if (!col || !cv) throw new Error(`${at}: no canvas`);
    expect(cv.width / cv.height, `${at}: aspect`).toBeCloseTo(16 / 9, 2);
    expect(Math.abs(cv.width - col.width) < 1.5 || Math.abs(cv.height - col.height) < 1.5, `${at}: the canvas fills its column one way`).toBe(true);
    if (w < 600) expect([cv.y, cv.width >= 0.9 * w], `${at}: phone: canvas first, full width`).toEqual([0, true]);
    else for (const sel of ['#editor', '#panel']) expect(visibleArea(cv, w, h), `${at}: canvas larger than ${sel}`).toBeGreaterThan(visibleArea(await boxOf(page, sel), w, h));
    await page.locator('#panel').getByRole('button', { name: 'copy share link', exact: true }).click();
    await expect(page.locator('#toast')).toBeVisible();
    const [column, canvas, divider, ...boxes] = await boxesOf(page, ['#viewport', '#view', '.ab-divider', ...OVERLAYS]);
    if (!column || !canvas || !divider) throw new Error(`${at}: no canvas column, canvas or divider`);
    if (w >= 600) expect(column.x + column.width, `${at}: the canvas column is inside the window`).toBeLessThanOrEqual(w + 0.5);
    for (const [i, b] of boxes.entries()) {
      const name = `${at} ${OVERLAYS[i] ?? ''}`;
      expect(b, `${name} shown`).not.toBeNull();
      if (!b) continue;
      expect(b.x, `${name} left`).toBeGreaterThanOrEqual(column.x - 0.5);
      expect(b.y, `${name} top`).toBeGreaterThanOrEqual(column.y - 0.5);
      expect(b.x + b.width, `${name} right`).toBeLessThanOrEqual(column.x + column.width + 0.5);
      expect(b.y + b.height, `${name} bottom`).toBeLessThanOrEqual(column.y + column.height + 0.5);
      for (let j = 0; j < i; j++) {
        const o = boxes[j];
        if (o) expect(intersect(b, o), `${name} ${JSON.stringify(b)} overlaps ${OVERLAYS[j] ?? ''} ${JSON.stringify(o)}`).toBe(false);
      }
    }
    // each label names its own side: A left of the divider, B right of it, both over the picture's width
    const [a, b] = [boxes[1], boxes[2]];
    const line = divider.x + divider.width / 2;
    expect(Math.abs(line - (canvas.x + 0.35 * canvas.width)), `${at}: divider at the split`).toBeLessThanOrEqual(1.5);
    if (a && b) {
      expect(a.x + a.width, `${at}: A left of the divider`).toBeLessThanOrEqual(line);
      expect(b.x, `${at}: B right of the divider`).toBeGreaterThanOrEqual(line);
      expect(a.x, `${at}: A over the picture`).toBeGreaterThanOrEqual(canvas.x - 0.5);
      expect(b.x + b.width, `${at}: B over the picture`).toBeLessThanOrEqual(canvas.x + canvas.width + 0.5);
    }
    // the table keeps every column reachable: it scrolls inside its box instead of running out
    const t = await page.locator('#measure').evaluate((el) => ({ sw: el.scrollWidth, cw: el.clientWidth, overflow: getComputedStyle(el).overflowX }));
    if (t.sw > t.cw) expect(t.overflow, `${at}: the wide table scrolls`).toBe('auto');
  }
  // the last good program kept drawing the whole time; fixed, the error list goes
  await page.evaluate(() => window.lab?.revert('techniques/triplanar.glsl'));
  await expect(page.locator('#errors')).toBeHidden();
  await expectRendered(page);
  await close();
  expect(consoleErrors).toEqual([]);
});
