// Shared e2e fixtures: open the lab at a URL and wait for its first complete frame, collect console
// errors (every test fails on one), and measure the canvas.
import { type Page, test as base, expect } from '@playwright/test';
import { type Rgba, channel } from './images';

/** Console noise that is not an error of ours. */
const HARMLESS = [/GPU stall due to ReadPixels/i, /Automatic fallback to software WebGL/i];

export const SMALL = 'size=480x270&gui=0';

/** Stylesheet for baseline screenshots: hides the text overlays (pixels only, not fonts). */
export const CANVAS_ONLY = 'e2e/canvas-only.css';

/** The console errors and uncaught exceptions of a page from now on (a page of another context too). */
export function collectConsoleErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' && !HARMLESS.some((h) => h.test(m.text()))) errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: async ({ page }, use) => {
    const errors = collectConsoleErrors(page);
    await use(errors);
    expect(errors, 'console errors').toEqual([]);
  },
});
export { expect };

/** Navigate and wait until the first frame with every texture loaded has been drawn. */
export async function openLab(page: Page, query: string): Promise<void> {
  await page.goto(`/?${query}`);
  await waitForLab(page);
}

/** After a navigation or reload: wait for window.lab and its first complete frame. */
export async function waitForLab(page: Page): Promise<void> {
  await page.waitForFunction(() => window.lab !== undefined);
  await page.evaluate(() => window.lab?.ready);
}

/** lab.set a technique and parameters, and wait for the frame that shows them. */
export async function set(page: Page, technique: string, params: Record<string, unknown>): Promise<void> {
  await page.evaluate(([t, p]) => window.lab?.set({ technique: t as string, params: p as Record<string, unknown> }), [technique, params] as const);
}

/** lab.fetches() of the current view. */
export const fetches = (page: Page) => page.evaluate(() => window.lab?.fetches());

/** Successful program swaps so far (lab.programVersion()). */
export const version = (page: Page) => page.evaluate(() => window.lab?.programVersion() ?? -1);

/** Put the editor's cursor at the end of a 1-based line of the shown file and type text there. */
export async function typeAtEndOfLine(page: Page, line: number, text: string): Promise<void> {
  await page.locator('#editor .cm-line').nth(line - 1).click();
  await page.keyboard.press('End');
  await page.keyboard.insertText(text);
}

export interface CanvasStats {
  width: number;
  height: number;
  mean: number;
  std: number;
  /** Largest standard deviation of one colour channel: an image can vary in hue at equal luminance. */
  channelStd: number;
  webgl2: boolean;
}

/** Luminance statistics of the canvas as drawn (read back through lab.pixels()). */
export async function canvasStats(page: Page): Promise<CanvasStats> {
  return page.evaluate(() => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const { width, height, data } = lab.pixels();
    let s = 0;
    let s2 = 0;
    const c = [0, 0, 0];
    const c2 = [0, 0, 0];
    const n = width * height;
    for (let i = 0; i < data.length; i += 4) {
      const y = 0.2126 * (data[i] ?? 0) + 0.7152 * (data[i + 1] ?? 0) + 0.0722 * (data[i + 2] ?? 0);
      s += y;
      s2 += y * y;
      for (let k = 0; k < 3; k++) {
        const v = data[i + k] ?? 0;
        c[k] = (c[k] ?? 0) + v;
        c2[k] = (c2[k] ?? 0) + v * v;
      }
    }
    const channelStd = Math.max(...c.map((m, k) => Math.sqrt(Math.max((c2[k] ?? 0) / n - (m / n) ** 2, 0))));
    const mean = s / n;
    const canvas = document.getElementById('view') as HTMLCanvasElement;
    const ctx = canvas.getContext('webgl2');
    return { width, height, mean, std: Math.sqrt(Math.max(s2 / n - mean * mean, 0)), channelStd, webgl2: ctx instanceof WebGL2RenderingContext };
  });
}

/**
 * The canvas's pixels as a plain array (rows bottom-up), for meanAbsDiff and friends. The page
 * returns the typed array itself: Playwright carries typed arrays as base64 (a 480x270 canvas in
 * ~40 ms), a plain array element by element (~2 s); the plain array is made here.
 */
export async function captureCanvas(page: Page): Promise<number[]> {
  return Array.from(await page.evaluate(() => window.lab?.pixels().data ?? new Uint8Array(0)));
}

/** The canvas as an image (rows bottom-up, GL order). */
export async function canvas(page: Page): Promise<Rgba> {
  return page.evaluate(() => {
    const p = window.lab?.pixels();
    if (!p) throw new Error('no lab');
    return { width: p.width, height: p.height, data: p.data }; // typed: see captureCanvas
  });
}

/** A hidden probe shader rendered with the current settings plus `params`; fails on its errors. */
export async function probe(page: Page, slug: string, params: Record<string, unknown> = {}): Promise<Rgba> {
  const r = await page.evaluate(([s, p]) => {
    const x = window.lab?.probe(s as string, p as Record<string, unknown>);
    if (!x) throw new Error('no lab');
    return { width: x.width, height: x.height, data: x.data, errors: x.errors, warnings: x.warnings }; // typed: see captureCanvas
  }, [slug, params] as const);
  expect(r.errors, `probe ${slug} errors`).toEqual([]);
  expect(r.warnings, `probe ${slug} warnings`).toEqual([]);
  return r;
}

/**
 * Per-pixel keys from the scene-axes probe: biplanar (major, median) plane code, the major axis
 * alone, and the object id (shaders/probes/scene-axes.glsl).
 */
export async function axes(page: Page): Promise<{ planes: Uint8Array; major: Uint8Array; id: Uint8Array; width: number; height: number }> {
  const img = await probe(page, 'scene-axes');
  const planes = channel(img, 0);
  return { planes, major: Uint8Array.from(planes, (v) => Math.floor(v / 3)), id: channel(img, 1), width: img.width, height: img.height };
}

export function meanAbsDiff(a: readonly number[], b: readonly number[]): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d += Math.abs((a[i] ?? 0) - (b[i] ?? 0));
  return d / Math.max(a.length, 1);
}

/** Every assertion a render must pass before anything technique-specific. */
export async function expectRendered(page: Page): Promise<CanvasStats> {
  const s = await canvasStats(page);
  expect(s.webgl2, 'WebGL2 context').toBe(true);
  // flat in luminance AND in every channel: a uniform fetch heatmap next to the sky differs in hue only
  const flat = `canvas is flat (luminance std ${s.std.toFixed(2)}, largest channel std ${s.channelStd.toFixed(2)})`;
  expect(Math.max(s.std, s.channelStd), flat).toBeGreaterThan(8);
  expect(await page.evaluate(() => window.lab?.errors() ?? ['no lab'])).toEqual([]);
  return s;
}
