// Data-driven over the registry: every technique, and every view it has, renders at a fixed time,
// is not flat, logs no error, and matches its committed baseline.
import { TECHNIQUES } from '../src/techniques';
import { CANVAS_ONLY, SMALL, expect, expectRendered, openLab, test } from './fixtures';

for (const t of TECHNIQUES) {
  const view = t.params.find((p) => p.name === 'view');
  // 'diff' needs a comparison, 'noise' a reference: e2e/compare.spec.ts covers both
  const views = view?.kind === 'choice' ? (t.baselineViews ?? view.options.filter((o) => o !== 'diff' && o !== 'noise')) : ['shaded'];
  for (const v of views) {
    test(`${t.slug} view=${v} renders and matches its baseline`, async ({ page, consoleErrors }) => {
      await openLab(page, `technique=${t.slug}&t=2&view=${v}&${SMALL}`);
      const s = await expectRendered(page);
      expect(s.width).toBe(480);
      await expect(page.locator('#view')).toHaveScreenshot(`${t.slug}-${v}.png`, { stylePath: CANVAS_ONLY });
      expect(consoleErrors).toEqual([]);
    });
  }
}
