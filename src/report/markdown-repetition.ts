// The report's repetition table for every method and blend on two textures (page-repetition.ts's
// data), the targets it is held to, and claim 8 judged again over all of them. Pure.
import type { RepetitionData, RepetitionRow } from './page-repetition';
import { HEX_NO_GAIN, ROTATIONS, ROTATING } from './page-repetition';
import { contrastGain } from '../registry/tiling';
import { dist } from '../scene-params';

export const REPETITION_TARGETS = {
  /** A cue is broken below this share of the plain repeat's strength above chance. */
  cueKept: 0.5,
  histogramContrast: 0.97,
  hexContrast: 0.95,
  varianceContrast: 0.95,
  /** Claim 8's quality bar: keep this share of the repeat's contrast (and break the phase cue). */
  claimContrast: 0.9,
} as const;

const f2 = (x: number): string => (Number.isFinite(x) ? x.toFixed(2) : '—');
const f3 = (x: number): string => (Number.isFinite(x) ? x.toFixed(3) : '—');
const label = (r: RepetitionRow): string => `${r.technique}${r.blend ? ` blend=${r.blend}` : ''}`;

/** The cues a row breaks against the plain repeat on the same texture. */
export function brokenBy(d: RepetitionData, r: RepetitionRow): string[] {
  const rep = d.rows.find((x) => x.texture === r.texture && x.technique === 'tiling-repeat');
  if (!rep) return [];
  const kept = (m: number, base: number, chance: number): boolean => m - chance < REPETITION_TARGETS.cueKept * (base - chance);
  const out: string[] = [];
  if (kept(r.phase, rep.phase, 0)) out.push('phase');
  if (kept(r.grid, rep.grid, 0)) out.push('grid');
  if (kept(r.features, rep.features, r.featuresChance)) out.push('features');
  return out;
}

/** The methods (and blends), labelled as the table labels them, that break all three cues on every texture. */
export function breakingAllCues(d: RepetitionData): string[] {
  const labels = [...new Set(d.rows.filter((r) => r.technique !== 'tiling-repeat').map(label))];
  return labels.filter((l) => d.rows.filter((r) => label(r) === l).every((r) => brokenBy(d, r).length === 3));
}

function targets(d: RepetitionData): string[] {
  const lines: string[] = [];
  const T = REPETITION_TARGETS;
  for (const tex of [...new Set(d.rows.map((r) => r.texture))]) {
    const rows = d.rows.filter((r) => r.texture === tex);
    const find = (t: string, b?: string) => rows.find((r) => r.technique === t && r.blend === b);
    const say = (ok: boolean, what: string) => lines.push(`- ${tex}: ${ok ? 'met' : '**missed**'}: ${what}`);
    for (const [t, b] of [['tiling-hex', 'linear'], ['tiling-histogram', undefined]] as const) {
      const r = find(t, b);
      if (r) say(brokenBy(d, r).length === 3, `${t} breaks all three cues (breaks: ${brokenBy(d, r).join(', ') || 'none'}; phase ${f3(r.phase)}, grid ${f3(r.grid)}, features ${f2(r.features)} at chance ${f2(r.featuresChance)})`);
    }
    const h = find('tiling-histogram');
    if (h) say(h.contrast >= T.histogramContrast, `tiling-histogram keeps contrast >= ${T.histogramContrast} (${f3(h.contrast)})`);
    const blending = rows.filter((r) => r.technique !== 'tiling-repeat');
    const closest = [...blending].sort((a, b) => a.w1 - b.w1)[0];
    if (h && closest) say(closest === h, `tiling-histogram has the smallest histogram distance of the blending methods (${f2(h.w1)} levels; smallest: ${label(closest)} ${f2(closest.w1)})`);
    const hex = find('tiling-hex', 'linear');
    if (hex) say(hex.contrast >= T.hexContrast, `tiling-hex keeps contrast >= ${T.hexContrast} (${f3(hex.contrast)})`);
    for (const v of rows.filter((r) => r.blend === 'variance')) say(v.contrast >= T.varianceContrast, `${v.technique} blend=variance keeps contrast >= ${T.varianceContrast} (${f3(v.contrast)}; linear ${f3(find(v.technique, 'linear')?.contrast ?? NaN)})`);
  }
  return lines;
}

/** What explains the missed targets, from measurements of the same page (absent from older reports). */
function whyLines(d: RepetitionData): string[] {
  if (!d.why || d.why.length === 0) return [];
  const at = (t: string) => d.why?.find((w) => w.texture === t);
  const list = (f: (w: NonNullable<RepetitionData['why']>[number]) => string) => d.why!.map((w) => `${w.texture} ${f(w)}`).join(', ');
  const hexDefault = (t: string) => d.rows.find((r) => r.texture === t && r.technique === 'tiling-hex' && r.blend === 'linear')?.contrast ?? NaN;
  return [
    'Why the histogram and contrast targets come out as they do (same view and measures):',
    '',
    `- **tiling-histogram is not the closest in histogram**: its inverse table is exact only for unfiltered texels. At variation = 0 (three identical copies: ` +
      `only the tables act) it already has contrast ${list((w) => f3(w.histogramAt0.contrast))} and W1 ${list((w) => f2(w.histogramAt0.w1))} against the plain repeat; ` +
      `magnified (distance ${dist.min}, level 0) ${list((w) => `${f3(w.histogramMagnified.contrast)} / W1 ${f2(w.histogramMagnified.w1)}`)}. The hardware interpolates the ` +
      "Gaussianised values (bilinear, trilinear, anisotropic) and the table maps the interpolated value, which is not the interpolation of the mapped colours: a " +
      "non-linear map of a filtered value sharpens it (contrast above 1). Minified, the per-level table (the Deliot-Heitz prefilter, here the mean colour of the texels " +
      'whose filtered Gaussian value falls on each entry) can only give a conditional mean. The blending methods with blend=variance keep unblended areas that are exact ' +
      'copies of the filtered source, which is why they end up closer in histogram.',
    `- **tiling-hex's contrast** at its default contrast gain (${contrastGain.default}, the default of Mikkelsen's demo for colour) is ${list((w) => f3(hexDefault(w.texture)))}; ` +
      (d.why.every((w) => w.hexNoGain) ? `without the gain (${HEX_NO_GAIN}: the weights as Mikkelsen's w^k times luminance alone) ${list((w) => `${f3(w.hexNoGain!.contrast)} (W1 ${f2(w.hexNoGain!.w1)})`)}; ` : '') +
      `with gain ${at('stones')?.hexGain.gain ?? d.why[0]!.hexGain.gain} it is ${list((w) => f3(w.hexGain.contrast))} (W1 ${list((w) => f2(w.hexGain.w1))}): on the bricks the wide blend zones mix mortar lines of ` +
      'three copies, and a sharper transition keeps them apart. The default stays the demo\'s; the row above is the default.',
    '',
  ];
}

/**
 * Claim 8 over every method and blend: the cheapest that breaks the phase cue and keeps the
 * contrast. Cheapest by the ratio to the plain repeat (`vsRepeat`), which the text prints: each
 * blend is timed in its own interleaved measurement, so absolute milliseconds of two blends come
 * from different minutes of a shared CPU (session 19: tiling-virtual variance at 1.73x the repeat
 * was ranked below linear at 1.65x on its milliseconds, and the verdict flipped).
 */
export function claim8Again(d: RepetitionData, texture = 'stones'): { best?: RepetitionRow; text: string } {
  const rows = d.rows.filter((r) => r.texture === texture && r.technique !== 'tiling-repeat');
  const good = rows.filter((r) => brokenBy(d, r).includes('phase') && r.contrast >= REPETITION_TARGETS.claimContrast);
  const cheapest = (a: RepetitionRow, b: RepetitionRow): number => a.vsRepeat - b.vsRepeat;
  const best = [...good].sort(cheapest)[0];
  const all3 = good.filter((r) => brokenBy(d, r).length === 3).sort(cheapest)[0];
  const text =
    `Claim 8 ("Method B is the best real-time choice") judged again by the same rule over every method and blend (${texture}, top view, ` +
    `SwiftShader): quality = breaks the phase cue and keeps >= ${REPETITION_TARGETS.claimContrast} of the repeat's contrast; best = the cheapest that passes: ` +
    `**${best ? label(best) : 'none'}**${best ? ` (${f2(best.vsRepeat)}x the repeat)` : ''}. ` +
    (all3 ? `The cheapest that also breaks all three cues: ${label(all3)} (${f2(all3.vsRepeat)}x). ` : 'None that passes breaks all three cues. ') +
    `Verdict: ${best?.technique !== 'tiling-virtual' ? 'contradicted' : best.blend === 'variance' ? 'confirmed only with blend=variance' : 'confirmed'}` +
    (best?.technique === 'tiling-virtual' && all3 && all3 !== best ? ` on this rule, which asks for the phase cue only; it leaves the features cue (${f2(best.features)}) that ${label(all3)} breaks. ` : '. ') +
    'SwiftShader times weigh ALU, not bandwidth; the GPU harness decides the cost side on real hardware.';
  return { best, text };
}

export function repetitionSection(d: RepetitionData): string[] {
  const head = ['texture', 'method', 'fetches (texture + table)', '× repeat (SwiftShader)', 'phase', 'grid', 'features (chance)', 'contrast kept', 'W1 to source (levels)', 'cues broken'];
  const body = d.rows.map((r) => [
    r.texture,
    label(r),
    `${f2(r.fetches)} + ${f2(r.table)}`,
    f2(r.vsRepeat),
    f3(r.phase),
    f3(r.grid),
    `${f2(r.features)} (${f2(r.featuresChance)})`,
    f3(r.contrast),
    f2(r.w1),
    r.technique === 'tiling-repeat' ? '—' : brokenBy(d, r).join(', ') || 'none',
  ]);
  const row = (c: string[]) => `| ${c.join(' | ')} |`;
  return [
    '### Repetition beyond iq: hex-tiling, histogram-preserving blending, the variance-preserving blend',
    '',
    `Top view, variation = 1, one tile = ${d.lagPx} px, objects = dominant, on the stones and on the structured bricks. Cues as above. ` +
      `**features** for ${ROTATING.join(', ')} (which rotates its copies) also searches every patch rotated in ${360 / ROTATIONS}° steps and mirrored, ` +
      'compared on the disc inscribed in the patch (which a rotation maps onto itself); its chance level is the plain repeat searched off its lattice the same way. ' +
      '**contrast kept** = luminance std over the plain repeat\'s on the same texture. **W1 to source** = Wasserstein-1 distance between the luminance ' +
      "histogram of the method's image and that of the plain repeat's (the source texture under the same light and mip level), in 8-bit levels: 0 for the repeat by construction. " +
      'Table reads are the inverse-table reads of tiling-histogram, counted apart. Times are interleaved per blend against the plain repeat in the same run, on a shared CPU: noisy.',
    '',
    row(head),
    row(head.map(() => '---')),
    ...body.map(row),
    '',
    'Targets:',
    '',
    ...targets(d),
    '',
    ...whyLines(d),
    claim8Again(d).text,
    '',
  ];
}
