// How converged the ground-truth reference is: node scripts/reference-check.mjs [--size WxH] [--n N]
//   [--brute N] [--techniques a,b] [--refine L] [--light encoded|linear] [--crops horizon,object] [--no-self] [--no-bias]
//   [--timing] [--truth N] [--set name=value,name=value]   (with --no-self, --techniques also picks the bias's)
// Prints, per technique, the reference at N/2 against N (orbit view; whole image and textured
// pixels away from silhouettes), then the reference against brute force at a high count on a
// 64x64 crop at the horizon and one on an object. With --timing only: what the report's cost table
// spends on references, per technique with the table's parameters, brute force at N without an
// estimate, every fetch read (the report's reference before the refined one, as it was drawn then)
// against the default refined reference.
// With --truth N (default --no-self --no-bias, --techniques as given): the reference at --n against
// the same mode at N x N rays (plain) on the crops, beside what its floor claims there.
// --set: parameters for the self-agreement, --truth and bias runs (e.g. --set contrast=0, or
// --set refgrid=square for the N x N grid everywhere), on top of each technique's defaults.
// Starts its own Vite dev server (as the report).
import { createServer } from 'vite';
import { chromium } from 'playwright-core';
import { GPU_ARGS, chromiumPath } from './chromium.mjs';

const arg = (name, dflt) => {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : dflt;
};
const [width, height] = arg('size', '480x270').split('x').map(Number);
const n = Number(arg('n', '8'));
const bruteN = Number(arg('brute', '32'));
const only = arg('techniques', '');
const refine = arg('refine', undefined); // refinement levels (the page's default when not given)
const light = arg('light', undefined); // reflight: how the reference averages (the page's default when not given)
const cropNames = arg('crops', 'horizon,object').split(',');
const timing = process.argv.includes('--timing');
const truthN = arg('truth', undefined);
const set = Object.fromEntries(
  (arg('set', '') || '')
    .split(',')
    .filter(Boolean)
    .map((kv) => {
      const [k = '', v = ''] = kv.split('=');
      return [k, v !== '' && Number.isFinite(Number(v)) ? Number(v) : v];
    }),
);

const server = await createServer({ server: { port: 0, host: '127.0.0.1', hmr: false, watch: null }, logLevel: 'error' });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? '';
const browser = await chromium.launch({ executablePath: chromiumPath(), args: GPU_ARGS });
try {
  const page = await browser.newPage({ baseURL: url, viewport: { width: width + 40, height: height + 40 } });
  page.on('pageerror', (e) => console.error(`[pageerror] ${e.message}`));
  await page.goto(`/?technique=triplanar&t=2&gui=0&size=${width}x${height}`);
  await page.waitForFunction(() => window.lab !== undefined);
  await page.evaluate(() => window.lab.ready);
  await page.evaluate("import('/src/report/page-reference.ts').then((m) => { window.__ref = m; })");
  const slugs = timing || truthN !== undefined || process.argv.includes('--no-self') ? [] : only ? only.split(',') : await page.evaluate(() => window.lab.techniques().map((t) => t.slug));
  // each technique with its own channels: a switch carries same-named values over (triplanar's
  // iChannel1, the stones normal map, would otherwise become tiling-virtual's index texture)
  const channels = await page.evaluate(() =>
    Object.fromEntries(window.lab.techniques().map((t) => [t.slug, Object.fromEntries(t.params.filter((p) => /^ch\d$/.test(p.name)).map((p) => [p.name, p.default]))])),
  );
  const extra = Object.fromEntries(
    Object.entries(channels).map(([s, ch]) => [s, { ...ch, ...(s === 'ray-differentials' ? { left: 'same' } : {}), ...(refine === undefined ? {} : { refine: Number(refine) }), ...(light === undefined ? {} : { reflight: light }), ...set }]),
  );
  if (timing) {
    const all = only ? only.split(',') : await page.evaluate(() => window.lab.techniques().map((t) => t.slug));
    console.log(`the cost table's references, ${width}x${height}, orbit view, N=${n}: brute force without an estimate, every fetch read, against the refined reference with its N/2 (s)`);
    let brute = 0;
    let refined = 0;
    for (const s of all) {
      const [r] = await page.evaluate(([s, n, ch]) => window.__ref.referenceTimes(window.lab, [s], n, ch), [s, n, channels]);
      brute += r.brute;
      refined += r.refined;
      console.log(`  ${r.technique.padEnd(18)} brute ${r.brute.toFixed(1).padStart(6)}  refined ${r.refined.toFixed(1).padStart(6)}  (${(r.refined / r.brute).toFixed(2)}x; refined ${r.refinedPixels.map((l) => `${l.pixels} px at ${l.n}`).join(', ') || 'none'})`);
    }
    console.log(`  ${'all'.padEnd(18)} brute ${brute.toFixed(1).padStart(6)}  refined ${refined.toFixed(1).padStart(6)}  (${(refined / brute).toFixed(2)}x)`);
  }
  if (slugs.length > 0) console.log(`reference self-agreement, ${width}x${height}, orbit view, N=${n / 2} vs N=${n}${refine === undefined ? '' : `, refine=${refine}`}${light === undefined ? '' : `, reflight=${light}`}${Object.keys(set).length ? `, ${JSON.stringify(set)}` : ''} (PSNR dB)`);
  for (const s of slugs) {
    const [r] = await page.evaluate(([s, n, extra]) => window.__ref.selfAgreement(window.lab, [s], n, extra), [s, n, extra]);
    console.log(`  ${r.technique.padEnd(18)} whole ${r.whole.toFixed(2)}  away from silhouettes ${r.interior.toFixed(2)}  (${r.seconds.toFixed(1)} s; refined ${r.refined.map((l) => `${l.pixels} px at ${l.n}`).join(', ') || 'none'})`);
  }
  // GL rows count from the bottom: the horizon band of the orbit view, and the sphere
  const crops = { horizon: [Math.round(width * 0.1), Math.round(height * 0.62), 64, 64], object: [Math.round(width * 0.42), Math.round(height * 0.3), 64, 64] };
  if (truthN !== undefined) {
    console.log(`the reference at N=${n} against the same at N=${truthN} (plain), ${width}x${height}, orbit view${light === undefined ? '' : `, reflight=${light}`} (PSNR dB; a floor above the error is not conservative)`);
    for (const s of only ? only.split(',') : ['triplanar']) {
      for (const [name, crop] of Object.entries(crops).filter(([name]) => cropNames.includes(name))) {
        const r = await page.evaluate(([s, c, n, m, extra]) => window.__ref.truthError(window.lab, s, c, n, m, extra), [s, crop, n, Number(truthN), extra[s] ?? {}]);
        console.log(`  ${s.padEnd(18)} ${name} [${crop}]: refined ${r.vsTruth.toFixed(2)} (its floor ${r.floor.toFixed(2)}; ${r.refined.map((l) => `${l.pixels} px at ${l.n}`).join(', ') || 'none'} in the crop)  plain ${r.plain.toFixed(2)} (floor ${r.plainFloor.toFixed(2)})`);
      }
    }
  }
  if (!timing && truthN === undefined && !process.argv.includes('--no-bias')) {
    // with --no-self, --techniques picks the techniques of the bias (triplanar by default)
    for (const t of process.argv.includes('--no-self') && only ? only.split(',') : ['triplanar'])
    for (const [name, crop] of Object.entries(crops).filter(([name]) => cropNames.includes(name))) {
      const b = await page.evaluate(([t, c, n, m, extra]) => window.__ref.bias(window.lab, t, c, n, m, extra), [t, crop, n, bruteN, { ...channels[t], ...(light === undefined ? {} : { reflight: light }), ...set }]);
      console.log(`bias, ${t}${light === undefined ? '' : `, reflight=${light}`}${Object.keys(set).length ? `, ${JSON.stringify(set)}` : ''}, ${name} crop [${crop}]: reference N=${n} vs brute N=${bruteN}: ${b.vsBrute.toFixed(2)} dB; reference floor (N/2 vs N) ${b.floor.toFixed(2)} dB; brute floor (${bruteN / 2} vs ${bruteN}) ${b.bruteFloor.toFixed(2)} dB; mean difference ${b.meanDiff.toFixed(2)} levels`);
    }
  }
} finally {
  await browser.close();
  await server.close();
}
