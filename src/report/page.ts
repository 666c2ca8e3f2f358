// The report's measurements that run INSIDE the lab page: the driver imports this module there
// through the dev server and calls its exports with window.lab. Here: the cost table and the
// reference's convergence; page-mapping.ts, page-weights.ts and page-tiling.ts hold the rest. They
// render the fixed views, build the masks e2e/mapping.spec.ts measures in (scene-axes probe) and
// compute region metrics; pixels never leave the page, only numbers (and two PNGs) come back.
import type { Lab } from '../app/lab-api';
import { psnr, ssim } from '../metrics/image-metrics';
import { interiorMask, paramKey, pngDataUrl, progress, references, show, tableReference } from './page-common';
import { regionMetrics } from './regions';
import { type Region, type ReportData, VIEWS } from './types';

export { blendRows, gradients, rayDifferentials } from './page-mapping';
export { tiling } from './page-tiling';
export { weights } from './page-weights';
export { adaptive } from './page-adaptive';
export { normals } from './page-normals';

/** The cost table (lab.measure over every technique, orbit view), plus the error away from silhouettes. */
export async function table(lab: Lab, slugs: string[], draws: number, params: Record<string, Record<string, unknown>>) {
  const { width: w, height: h } = await show(lab, 'triplanar', { ...VIEWS.orbit, view: 'shaded', k: 8 });
  const interior = interiorMask(lab, w, h);
  const regions: Record<string, Region> = {};
  // the timed draws come first, then one reference per technique: a line for each as it is done
  let last = performance.now();
  progress(`timing ${slugs.length} techniques, ${draws} draws each, then their references`);
  const measurement = await lab.measure({
    techniques: slugs,
    draws,
    reference: true,
    params,
    onTimed: () => {
      progress(`timed draws: ${((performance.now() - last) / 1000).toFixed(1)} s`);
      last = performance.now();
    },
    onReference: (slug, p, img, ref, seconds) => {
      const now = performance.now();
      references.set(slug, { key: paramKey(p), image: ref, seconds });
      regions[slug] = regionMetrics(img, ref.levels, w, h, interior, ref.noise?.levels);
      const refined = ref.noise?.refined.map((l) => `${l.pixels} px at ${l.n}×${l.n}`).join(', ');
      progress(`reference ${Object.keys(regions).length}/${slugs.length}, ${slug}: ${((now - last) / 1000).toFixed(1)} s${refined ? ` (refined ${refined})` : ''}`);
      last = now;
    },
  });
  return { measurement, interior: regions };
}

/**
 * How converged the reference is: N/2 x N/2 rays against N x N (triplanar, orbit view), for the
 * reference and for the brute-force mode, timed; and the reference as a PNG.
 */
export async function convergence(lab: Lab, n: number): Promise<ReportData['referenceConvergence'] & { png: string }> {
  const { width: w, height: h } = await show(lab, 'triplanar', { ...VIEWS.orbit, view: 'shaded', k: 8, samples: n });
  const interior = interiorMask(lab, w, h);
  const agree = async (quality: 'reference' | 'brute') => {
    // the reference is the cost table's where it rendered this very state (triplanar, k = 8, orbit), with its time
    const hit = quality === 'reference' ? tableReference(lab) : undefined;
    const t0 = performance.now();
    const r = hit?.image ?? (await lab.reference({ quality }));
    const seconds = hit?.seconds ?? (performance.now() - t0) / 1000;
    const a = r.noise?.levels ?? r.levels;
    return { r, psnr: psnr(a, r.levels), ssim: ssim(a, r.levels, w, h), interiorPsnr: regionMetrics(a, r.levels, w, h, interior).psnr, seconds };
  };
  const { r, ...ref } = await agree('reference');
  const { r: _brute, ...brute } = await agree('brute');
  return { n, half: r.noise?.n ?? n, ...ref, refined: r.noise?.refined ?? [], float: r.float, brute, png: pngDataUrl(r.data, w, h) };
}
export { repetition } from './page-repetition';
