// The first frame: its textures load while the program compiles (requested before the compile
// finishes), and no frame is drawn without them: the first frame drawn is the textured one.
import { SMALL, expect, expectRendered, test } from './fixtures';

test('the first frame waits for its textures, which load while the program compiles', async ({ page, consoleErrors }) => {
  // hold the material back until the program has compiled and frames are ticking
  let release: () => void = () => undefined;
  const held = new Promise<void>((r) => (release = r));
  let requested = false;
  await page.route('**/textures/stones.png', async (route) => {
    requested = true;
    await held;
    await route.continue();
  });
  await page.addInitScript(() => {
    const w = window as unknown as { compiledAt?: number };
    window.addEventListener('lab:program', (e) => {
      if ((e as CustomEvent<{ kind: string }>).detail.kind === 'compile') w.compiledAt ??= performance.now();
    });
  });
  await page.goto(`/?technique=triplanar&t=2&${SMALL}`);
  await page.waitForFunction(() => window.lab !== undefined && window.lab.programVersion() >= 1);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 200)))));
  expect(requested, 'the texture was asked for').toBe(true);
  const before = await page.evaluate(() => window.lab?.frameStats());
  expect(before?.shownVersion, 'no frame shown while its texture is loading').toBe(-1);
  release();
  await page.evaluate(() => window.lab?.ready);
  const after = await page.evaluate(() => window.lab?.frameStats());
  expect(after?.shownVersion).toBeGreaterThanOrEqual(1);
  const requestedAt = await page.evaluate(() => performance.getEntriesByType('resource').find((r) => r.name.includes('/textures/stones.png'))?.startTime ?? NaN);
  const compiledAt = await page.evaluate(() => (window as unknown as { compiledAt?: number }).compiledAt ?? NaN);
  expect(Number.isFinite(compiledAt), 'the program compiled').toBe(true);
  // asked for before the compile finished: the first draw, after it, would only then have asked
  expect(requestedAt, 'the texture request started before the compile finished').toBeLessThan(compiledAt);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});
