// The eight claims of texture-mapping-advanced.md (the shader-development reference the report
// checks), each decided from the report's measurements by a threshold stated here
// (and printed in the report). Pure code: the same data always gives the same verdicts.
import { claim8Again } from './markdown-repetition';
import { f2, f3 } from './format';
import { differenceResolved } from './resolution';
import { REPEAT, type ReportData, TILING_METHODS } from './types';

export type Verdict = 'confirmed' | 'contradicted' | 'not resolved' | 'not measurable here';

export interface Claim {
  id: number;
  claim: string;
  measurement: string;
  verdict: Verdict;
}

/** Every threshold a verdict uses. */
export const THRESHOLDS = {
  /** Claim 2: "visually equivalent" = at least this SSIM and PSNR where the two can differ. */
  equivalentSsim: 0.98,
  equivalentPsnrDb: 35,
  /** Claim 4: a weights-view step this large (of 255) between neighbours on one surface is a jump. */
  weightJump: 32,
  /** Claim 5: the texture()/textureGrad() differences must lie this much where the projection planes change within a quad. */
  seamShare: 0.9,
  /** Claim 5: grad must beat texture() near the seams by this much, and be this close to its own error elsewhere. */
  seamGainDb: 1,
  seamResidualDb: 3,
  /** Claim 6: hardware "breaks" mip selection when this share of near-silhouette pixels is > 1 level off. */
  brokenShare: 0.05,
  /** Claim 6: ray differentials "fix" it when they leave at most this fraction of hardware's wrong pixels. */
  fixedFraction: 0.25,
  /** Claims 7, 8: a cue is broken when less than this fraction of the plain repeat's strength (above chance) is left. */
  cueKept: 0.5,
  /** Claim 8: quality also means keeping this share of the plain repeat's luminance contrast (std). */
  contrastKept: 0.9,
} as const;

// with units, for running text (format.ts has the table cells)
const db = (v: number): string => (Number.isFinite(v) ? `${v.toFixed(1)} dB` : v > 0 ? '∞ dB' : '—');
const pct = (a: number, b: number): string => `${((100 * a) / Math.max(b, 1)).toFixed(1)}%`;
const ms = (v: number): string => `${v.toFixed(v < 10 ? 2 : 1)} ms`;
const floor = (r: { floor?: { psnr: number } }): string => (r.floor ? `floor ${db(r.floor.psnr)}` : 'no floor');

/** The fetch counts that text states (its "Method B": 2 main fetches + 1 index fetch). */
const STATED_FETCHES: Record<string, number> = { triplanar: 3, biplanar: 2, 'tiling-offset': 4, 'tiling-voronoi': 9, 'tiling-virtual': 3 };

function claim1(d: ReportData): Claim {
  const rows = Object.entries(STATED_FETCHES).map(([slug, want]) => {
    const r = d.table.rows.find((x) => x.technique === slug);
    return { slug, want, r, ok: r !== undefined && r.fetches.mean === want && r.fetches.max === want };
  });
  const measurable = rows.every((x) => x.r && x.r.fetches.pixels > 0);
  return {
    id: 1,
    claim: 'Triplanar costs 3 fetches, biplanar 2; Method A 4, Voronoi 9, Method B 2 (+1 index).',
    measurement:
      'Exact per-pixel fetch count read-out (every fetch goes through one counting wrapper), mean / max over textured pixels, orbit view: ' +
      rows.map((x) => `${x.slug} ${x.r ? `${f2(x.r.fetches.mean)} / ${x.r.fetches.max}` : '—'} (seed ${x.want}${x.slug === 'tiling-virtual' ? ' = 2 + 1 index' : ''})`).join(', ') +
      '.',
    verdict: !measurable ? 'not measurable here' : rows.every((x) => x.ok) ? 'confirmed' : 'contradicted',
  };
}

function claim2(d: ReportData): Claim {
  const t = THRESHOLDS;
  const hi = d.blend.filter((r) => r.k >= 8);
  const lo = d.blend.filter((r) => r.k < 8);
  const eq = (r: (typeof d.blend)[number]): boolean => r.blend.ssim >= t.equivalentSsim && r.blend.psnr >= t.equivalentPsnrDb;
  const cell = (r: (typeof d.blend)[number]): string => `k=${r.k} ${r.view}: SSIM ${f3(r.blend.ssim)}, ${db(r.blend.psnr)}`;
  const measurable = hi.length > 0 && hi.every((r) => r.blend.pixels > 0);
  return {
    id: 2,
    claim: 'Biplanar is visually equivalent to triplanar for k >= 8.',
    measurement:
      `Biplanar vs triplanar at the same k, over the object pixels whose normal is not axis-aligned (elsewhere both equal one planar fetch): ` +
      `${hi.map(cell).join('; ')}. For comparison below 8: ${lo.map(cell).join('; ')}. ` +
      `Equivalent means SSIM >= ${t.equivalentSsim} and PSNR >= ${t.equivalentPsnrDb} dB; ${hi.filter(eq).length} of the ${hi.length} (view, k >= 8) cases pass${hi.filter((r) => !eq(r)).map((r) => `; fails: k=${r.k} ${r.view}`).join('')}.`,
    verdict: !measurable ? 'not measurable here' : hi.every(eq) ? 'confirmed' : 'contradicted',
  };
}

function claim3(d: ReportData): Claim {
  const row = (s: string) => d.table.rows.find((r) => r.technique === s);
  const bi = row('biplanar');
  const tri = row('triplanar');
  const u = d.table.untextured.medianMs;
  const texBi = bi ? bi.gpu.medianMs - u : NaN;
  const texTri = tri ? tri.gpu.medianMs - u : NaN;
  return {
    id: 3,
    claim: 'Biplanar is faster where the GPU is bandwidth-limited.',
    measurement:
      `SwiftShader rasterises on the CPU (${d.machine.cores} cores, textures in CPU caches and RAM): there is no GPU memory bandwidth to be limited by, ` +
      `so the condition of the claim cannot be produced here. What this machine shows: biplanar ${bi ? ms(bi.gpu.medianMs) : '—'} vs triplanar ` +
      `${tri ? ms(tri.gpu.medianMs) : '—'} per frame (ratio ${bi && tri ? f2(bi.gpu.medianMs / tri.gpu.medianMs) : '—'}), the texturing part above the untextured ` +
      `scene (${ms(u)}) ${ms(texBi)} vs ${ms(texTri)} (ratio ${f2(texBi / texTri)}) for 2 vs 3 fetches (ratio 0.67).`,
    verdict: 'not measurable here',
  };
}

/** Where the weight jumps are, relative to the cube diagonal (empty without jumps). */
export function jumpPlace(w: ReportData['weights']): string {
  if (w.jumpsMajor + w.jumpsMedian === 0) return '';
  const near = w.jumpDegMax < w.switchDegMax / 2;
  return (
    `The jumps lie within ${f2(w.jumpDegMax)}° of the cube diagonal, of the up to ${f2(w.switchDegMax)}° the switch pairs span` +
    (near ? ': near the diagonal both remapped weights approach 0, so their ratio, and with it the blend, turns within a pixel. ' : '. ')
  );
}

function claim4(d: ReportData): Claim {
  const w = d.weights;
  const t = THRESHOLDS;
  const diagOk = w.diagonals.every((x) => x.ok === 8 && x.bad === 0);
  const pure = w.alignedPure / Math.max(w.aligned, 1);
  const ok = pure >= 0.999 && w.alignedMaxDiff === 0 && diagOk && w.jumpsMajor + w.jumpsMedian === 0;
  return {
    id: 4,
    claim: 'Remapped weight is 1 on an axis-aligned normal and 0 at the cube diagonal; transitions are smooth.',
    measurement:
      `k=${w.k}. Axis-aligned pixels (orbit view): ${pct(w.alignedPure, w.aligned)} of ${w.aligned} show exactly one projection (weight 1) in view=weights, ` +
      `largest difference to one planar fetch there ${w.alignedMaxDiff} levels. Exact cube diagonals: ${w.diagonals.map((x) => `k=${x.k} ${x.ok}/8 finite with weights summing to 1`).join(', ')} ` +
      `(the remapped value itself, ~1e-4 there, is internal to the shader and not read back). Seam close-up, neighbouring sphere pixels in view=weights, ` +
      `largest step (of 255) and pairs with a jump (>= ${t.weightJump}): across a major-axis switch ${w.stepMajor}, ${w.jumpsMajor} of ${w.pairsMajor} pairs; ` +
      `across a median switch (where the median weight must be 0) ${w.stepMedian}, ${w.jumpsMedian} of ${w.pairsMedian}; within one plane pair ${w.stepElsewhere}. ` +
      `${jumpPlace(w)}Triplanar over the same switch pairs: ${w.stepTriplanar}, ${w.jumpsTriplanar} jumps.`,
    verdict: w.aligned === 0 || w.pairsMajor + w.pairsMedian === 0 ? 'not measurable here' : ok ? 'confirmed' : 'contradicted',
  };
}

/** Claim 4 for biplanar-adaptive, against the same thresholds (absent from reports made before it). */
function claim4Adaptive(d: ReportData): Claim[] {
  const a = d.adaptive;
  if (!a) return [];
  const t = THRESHOLDS;
  const finite = a.nonFinite.every((x) => x.pixels === 0);
  const ok = a.alignedPure / Math.max(a.aligned, 1) >= 0.999 && finite && a.near.adaptive.jumps === 0 && a.near.adaptive.max < t.weightJump;
  return [
    {
      id: 4,
      claim: `The same for biplanar-adaptive (k=${a.k}, three-plane zone ${a.zone}° around each cube diagonal).`,
      measurement:
        `Axis-aligned pixels (orbit view): ${pct(a.alignedPure, a.aligned)} of ${a.aligned} show one projection at weight 1. Non-finite pixels over the orbit and seam views: ` +
        `${a.nonFinite.map((x) => `k=${x.k} ${x.pixels}`).join(', ')} (the exact-diagonal probe tests sampleBiplanar only). Seam close-up, the ${a.near.adaptive.pairs} neighbouring sphere pixel pairs within ` +
        `${a.zone}° of a diagonal, largest step in view=weights (of 255) and pairs with a jump (>= ${t.weightJump}): adaptive ${a.near.adaptive.max}, ${a.near.adaptive.jumps} jumps; ` +
        `biplanar over the same pairs ${a.near.biplanar.max}, ${a.near.biplanar.jumps}; triplanar ${a.near.triplanar.max}, ${a.near.triplanar.jumps}; adaptive over the whole sphere ${a.sphereMax}. ` +
        `Its price, orbit view: ${f2(a.fetches.mean)} fetches per textured pixel (max ${a.fetches.max}); against triplanar in claim 2's blend region SSIM ${f3(a.blendOrbit.ssim)} ` +
        `(${db(a.blendOrbit.psnr)}), seam view ${f3(a.blendSeam.ssim)} (${db(a.blendSeam.psnr)}).`,
      verdict: a.aligned === 0 || a.near.adaptive.pairs === 0 ? 'not measurable here' : ok ? 'confirmed' : 'contradicted',
    },
  ];
}

function claim5(d: ReportData): Claim {
  const g = d.gradients;
  const t = THRESHOLDS;
  const text = 'texture() shows seams at projection boundaries; textureGrad() removes them.';
  const tex = g.rows.find((r) => r.lookup === 'texture');
  const hw = g.rows.find((r) => r.lookup === 'grad' && r.derivatives === 'hardware');
  const grad = g.rows.find((r) => r.lookup === 'grad' && r.derivatives === 'analytic');
  if (!tex || !hw || !grad || tex.seams.pixels === 0 || g.majorSwitch === 0) return { id: 5, claim: text, measurement: 'no seam pixels in view', verdict: 'not measurable here' };
  const share = g.differ > 0 ? g.differOnSwitch / g.differ : 0;
  const seams = g.coarser / g.majorSwitch >= 0.5 && share >= t.seamShare;
  const removed = [hw, grad].every((r) => r.seams.psnr >= tex.seams.psnr + t.seamGainDb && r.seams.psnr >= r.elsewhere.psnr - t.seamResidualDb);
  // the ranking of textureGrad over texture() near the seams rests on their errors against the reference
  const resolved = [hw, grad].every((r) => differenceResolved(r.seams, tex.seams) !== false);
  const near = (r: typeof tex): string => `${db(r.seams.psnr)} / SSIM ${f3(r.seams.ssim)} (elsewhere ${db(r.elsewhere.psnr)})`;
  return {
    id: 5,
    claim: text,
    measurement:
      `Seam close-up, biplanar planes, k=8. On ${g.majorSwitch} pixels where the major axis flips inside a 2x2 quad, texture() samples >= 2 mip levels ` +
      `coarser than textureGrad() on ${pct(g.coarser, g.majorSwitch)}. With the same (hardware) derivatives the two lookups differ (> 4 levels) on ${g.differ} ` +
      `pixels, ${pct(g.differOnSwitch, g.differ)} of them within 1 px of a 2x2 quad whose pixels use different planes (on one object or across ` +
      `a silhouette). Against the reference near the seams: texture() ${near(tex)}, ` +
      `textureGrad() hardware ${near(hw)}, analytic ${near(grad)}. Confirmed needs: >= 50% of the flip pixels >= 2 levels coarser and >= ${pct(t.seamShare, 1)} ` +
      `of the differences where the planes change (seams exist), and both textureGrad() variants >= ${t.seamGainDb} dB better than texture() near the seams and ` +
      `within ${t.seamResidualDb} dB of their own error elsewhere (no seam left); the textureGrad()/texture() difference larger than the reference's ` +
      `noise floor near the seams (${floor(tex.seams)}), else not resolved.`,
    verdict: !resolved ? 'not resolved' : seams && removed ? 'confirmed' : 'contradicted',
  };
}

function claim6(d: ReportData): Claim {
  const r = d.rayDiff;
  const t = THRESHOLDS;
  const by = (m: string) => r.rows.find((x) => x.derivatives === m);
  const hw = by('hardware');
  const an = by('analytic');
  const quad = by('quad');
  const cone = by('cone');
  if (!hw || !an || r.nearPixels === 0) {
    return { id: 6, claim: 'Hardware derivatives break mip selection in ray marching; ray differentials fix it.', measurement: 'no silhouette pixels', verdict: 'not measurable here' };
  }
  const broken = hw.wrongMipNear / r.nearPixels >= t.brokenShare;
  const fewer = an.wrongMipNear <= t.fixedFraction * hw.wrongMipNear;
  const noWorse = an.silhouettes.psnr >= hw.silhouettes.psnr;
  // "no worse" below the reference's floor cannot be told from "worse"
  const unresolved = !noWorse && differenceResolved(an.silhouettes, hw.silhouettes) === false;
  const fixed = fewer && noWorse;
  const line = (x: typeof hw | undefined, name: string): string =>
    x ? `${name} ${x.wrongMipNear} (${pct(x.wrongMipNear, r.nearPixels)}), PSNR ${db(x.silhouettes.psnr)}` : `${name} —`;
  return {
    id: 6,
    claim: 'Hardware derivatives break mip selection in ray marching; ray differentials fix it.',
    measurement:
      `Orbit view, within 2 px of a silhouette (${r.nearPixels} textured pixels): pixels whose mip level is > 1 level off the supersampled-footprint reference, ` +
      `and PSNR against the ground-truth reference there: ${line(hw, 'hardware')}; ${line(quad, 'quad (seed rd + dFdx(rd))')}; ${line(an, 'analytic')}${cone ? `; ${line(cone, 'ray cone')}` : ''}. ` +
      `Broken = hardware >= ${pct(t.brokenShare, 1)} wrong; fixed = analytic <= ${t.fixedFraction}x hardware's count and PSNR no worse ` +
      `(a PSNR difference within the reference's noise floor there, ${floor(an.silhouettes)}, is not resolved).`,
    verdict: !broken || !fewer ? 'contradicted' : fixed ? 'confirmed' : unresolved ? 'not resolved' : 'contradicted',
  };
}

export type Cue = 'phase' | 'grid' | 'features';
export const CUES: readonly Cue[] = ['phase', 'grid', 'features'];

/** The cues a repetition method breaks: it keeps less than THRESHOLDS.cueKept of the plain repeat's strength above chance. */
export function brokenCues(d: ReportData, technique: string): Cue[] {
  const rep = d.tiling.rows.find((r) => r.technique === REPEAT)?.cues;
  const m = d.tiling.rows.find((r) => r.technique === technique)?.cues;
  if (!rep || !m) return [];
  const chance: Record<Cue, number> = { phase: 0, grid: 0, features: d.tiling.featuresChance };
  return CUES.filter((c) => m[c] - chance[c] < THRESHOLDS.cueKept * (rep[c] - chance[c]));
}

function claim7(d: ReportData): Claim {
  const sets = TILING_METHODS.map((m) => ({ m, cues: brokenCues(d, m) }));
  const key = (c: Cue[]): string => c.join('+') || 'none';
  const distinct = new Set(sets.map((s) => key(s.cues))).size === sets.length && sets.every((s) => s.cues.length > 0);
  const row = (s: string): string => {
    const c = d.tiling.rows.find((r) => r.technique === s)?.cues;
    return c ? `${s} phase ${f2(c.phase)}, grid ${f2(c.grid)}, features ${f2(c.features)}` : `${s} —`;
  };
  return {
    id: 7,
    claim: 'Each repetition method breaks a different cue of tiling (phase, grid, unique features).',
    measurement:
      `Top view, one tile = ${d.tiling.lagPx} px. ${[REPEAT, ...TILING_METHODS].map(row).join('; ')}; features at chance (repeat searched off the lattice) ` +
      `${f2(d.tiling.featuresChance)}. Broken cues: ${sets.map((s) => `${s.m}: ${key(s.cues)}`).join(', ')}. Confirmed needs three different, non-empty sets.`,
    verdict: d.tiling.rows.length < 4 ? 'not measurable here' : distinct ? 'confirmed' : 'contradicted',
  };
}

function claim8(d: ReportData): Claim {
  if (d.repetition) {
    // judged over every method and blend the repetition section measured, hex-tiling and histogram blending included
    const again = claim8Again(d.repetition);
    const ok = again.best?.technique === 'tiling-virtual' && again.best.blend !== 'variance';
    return { id: 8, claim: 'Method B is the best real-time choice (cost vs quality).', measurement: again.text, verdict: again.best ? (ok ? 'confirmed' : 'contradicted') : 'not measurable here' };
  }
  const t = THRESHOLDS;
  const rep = d.tiling.rows.find((r) => r.technique === REPEAT)?.cues;
  const gpu = (s: string): number => d.tiling.measurement.rows.find((r) => r.technique === s)?.gpu.medianMs ?? NaN;
  const cands = TILING_METHODS.map((m) => {
    const c = d.tiling.rows.find((r) => r.technique === m)?.cues;
    const contrast = c && rep ? c.std / rep.std : NaN;
    const good = brokenCues(d, m).includes('phase') && contrast >= t.contrastKept;
    return { m, ms: gpu(m), contrast, good };
  });
  const best = cands.filter((c) => c.good).sort((a, b) => a.ms - b.ms)[0];
  return {
    id: 8,
    claim: 'Method B is the best real-time choice (cost vs quality).',
    measurement:
      `Top view, GPU median per frame (repeat ${ms(gpu(REPEAT))}): ${cands.map((c) => `${c.m} ${ms(c.ms)} (x${f2(c.ms / gpu(REPEAT))}), contrast kept ${f2(c.contrast)}${c.good ? '' : ', fails quality'}`).join('; ')}. ` +
      `Quality = breaks the phase cue and keeps >= ${t.contrastKept} of the repeat's luminance std; best = the cheapest that passes: ${best?.m ?? 'none'}. ` +
      `Costs are SwiftShader's (CPU), where a fetch costs ALU time rather than bandwidth.`,
    verdict: cands.some((c) => !Number.isFinite(c.ms)) ? 'not measurable here' : best?.m === 'tiling-virtual' ? 'confirmed' : 'contradicted',
  };
}

export function claims(d: ReportData): Claim[] {
  return [claim1(d), claim2(d), claim3(d), claim4(d), ...claim4Adaptive(d), claim5(d), claim6(d), claim7(d), claim8(d)];
}
