// Program pinning per owner on a running page: a measurement pins its programs, and the frames the
// page keeps drawing meanwhile (the compositor pins and unpins its own each frame) cannot release
// them, so a measurement over every technique with a full program cache evicts none of its
// programs and compiles none twice. The page reports each compile and eviction as a "lab:program"
// window event (app/app.ts PROGRAM_EVENT), which costs nothing unless a program is compiled.
import { expect, openLab, test } from './fixtures';

interface ProgramEvent {
  kind: 'compile' | 'evict';
  slug: string;
  reference: boolean;
  instrumented: boolean;
}

declare global {
  interface Window {
    programEvents?: ProgramEvent[];
  }
}

test('lab.measure over every technique on an unpaused page, after more than 16 programs, recompiles and evicts none of its programs', async ({ page, consoleErrors }) => {
  test.setTimeout(300_000);
  await page.addInitScript(() => {
    window.programEvents = [];
    window.addEventListener('lab:program', (e) => window.programEvents?.push((e as CustomEvent<ProgramEvent>).detail));
  });
  await openLab(page, 'technique=triplanar&samples=2&size=160x90&gui=0'); // no t=: time runs
  const slugs = await page.evaluate(() => window.lab?.techniques().map((t) => t.slug) ?? []);
  expect(slugs.length).toBeGreaterThanOrEqual(8);
  // fill the program cache (16) past its size: every technique and its reference variant, then the probes
  for (const technique of slugs) await page.evaluate((technique) => window.lab?.set({ technique, params: { quality: 'reference' } }), technique);
  await page.evaluate(() => window.lab?.set({ params: { quality: 'normal' } }));
  for (const probe of ['scene-axes', 'planar-reference', 'biplanar-weights']) {
    const r = await page.evaluate((probe) => window.lab?.probe(probe).errors, probe);
    expect(r).toEqual([]);
  }
  const compiledBefore = await page.evaluate(() => window.programEvents?.filter((e) => e.kind === 'compile').length ?? 0);
  expect(compiledBefore).toBeGreaterThan(16);

  const t0 = await page.evaluate(() => window.lab?.state().time ?? 0);
  const { m, during, paused, after } = await page.evaluate(async (techniques) => {
    const start = window.programEvents?.length ?? 0;
    const m = await window.lab?.measure({ techniques, draws: 3 });
    return { m, during: window.programEvents?.slice(start) ?? [], paused: window.lab?.state().paused, after: window.lab?.state().time ?? 0 };
  }, slugs);
  if (!m) throw new Error('no measurement');
  // the page kept running through the measurement
  expect(paused).toBe(false);
  expect(after).toBeGreaterThan(t0);
  // every image of it shows the instant it started at
  expect(m.time).toBeGreaterThanOrEqual(t0);
  expect(m.time).toBeLessThan(after);
  // the cache was under pressure during the run (something was evicted)...
  expect(during.filter((e) => e.kind === 'evict').length).toBeGreaterThan(0);
  // ...but no measured program once the measurement had it: an eviction of one is only allowed
  // before the measurement reached it, which then compiles it (once) after the eviction
  const measured = new Set([...slugs, 'untextured', 'tiling-repeat']);
  const isCompileOf = (slug: string, instrumented: boolean) => (e: ProgramEvent) => e.kind === 'compile' && !e.reference && e.slug === slug && e.instrumented === instrumented;
  const evictedInUse = during.flatMap((e, i) => {
    if (e.kind !== 'evict' || e.reference || !measured.has(e.slug)) return [];
    const takenBefore = during.slice(0, i).some(isCompileOf(e.slug, e.instrumented));
    const takenAfter = during.slice(i + 1).some(isCompileOf(e.slug, e.instrumented));
    return takenBefore || !takenAfter ? [`${e.slug} evicted at event ${i}`] : [];
  });
  expect(evictedInUse).toEqual([]);
  const compiles = during.filter((e) => e.kind === 'compile').map((e) => `${e.slug}${e.reference ? ' (reference)' : ''}${e.instrumented ? ' (instrumented)' : ''}`);
  expect(compiles.filter((c, i) => compiles.indexOf(c) !== i)).toEqual([]);
  // every row was measured with a live program
  expect(m.rows.map((r) => r.technique)).toEqual(slugs);
  for (const r of m.rows) {
    expect(r.fetches.pixels, r.technique).toBeGreaterThan(1000);
    expect(r.fetches.mean, r.technique).toBeGreaterThanOrEqual(1);
    expect(r.reference?.ssim ?? 0, r.technique).toBeGreaterThan(0.2);
  }
  expect(consoleErrors).toEqual([]);
});
