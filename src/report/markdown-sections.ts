// The report's measured sections (1-5) as Markdown lines. Pure: every number from the ReportData.
import { MEASURE_HEADER, measureRows } from '../metrics/measure-table';
import { THRESHOLDS, brokenCues, jumpPlace } from './claims';
import { f2, f3, ms, pct, region, table } from './format';
import { errorResolved, resolvedCell } from './resolution';
import { REPEAT, type ReportData, TILING_METHODS } from './types';

export function costTable(d: ReportData): string[] {
  const head = [...MEASURE_HEADER, 'away from silhouettes: PSNR / SSIM (floor)', 'resolved: whole / away'];
  const rows = measureRows(d.table).map((r) => {
    const inner = d.tableInterior[r[0] ?? ''];
    const ref = d.table.rows.find((x) => x.technique === r[0])?.reference;
    const whole = ref?.floor ? errorResolved({ pixels: 1, psnr: ref.psnr, ssim: ref.ssim, floor: ref.floor }) : undefined;
    const away = inner ? errorResolved(inner) : undefined;
    return [...r, inner ? region(inner) : '—', whole === undefined && away === undefined ? '—' : `${resolvedCell(whole)} / ${resolvedCell(away)}`];
  });
  const px = Object.values(d.tableInterior)[0]?.pixels ?? 0;
  return [
    '## 1. Cost and error of every technique',
    '',
    'Orbit view, every technique with its defaults except `ray-differentials` with `left=same` (the whole frame uses the chosen derivatives) ' +
      'and the `tiling-*` techniques with `objects=dominant` (one plane per pixel on the objects too, so each method costs its own fetch count; ' +
      'the default `objects=biplanar` runs the method twice in the objects\' blend bands). ' +
      'All of them on one material, the scene\'s texture (iChannel0, the header\'s): a technique whose own default differs takes it ' +
      '(`gradients`, whose default is `uv-checker`); the other channels (normal map, index texture) are each technique\'s own where its default differs. ' +
      '`gradients` defaults to `lookup=texture`: section 3 compares both lookups. The whole-image error against the reference includes the ' +
      'geometric aliasing of one ray per pixel at every silhouette and at the horizon, the same for all techniques; the last column leaves out ' +
      `pixels within 2 px of an object edge (${px} textured pixels remain), so only texture filtering differs there. ` +
      'Every figure against the reference carries the reference\'s noise floor over the same pixels (the reference at N/2 against N); ' +
      '*resolved* = the error is at least twice its floor in RMSE, so it says something about the technique and not about the reference ' +
      '(see "How it was measured").',
    '',
    ...table(head, rows),
    '',
    '![triplanar, orbit view](report/triplanar-orbit.png) ![its reference](report/reference-triplanar.png)',
    '',
    `*Left: triplanar (k = 8). Right: its reference (${d.options.n}×${d.options.n} rays on the adaptive grid, each filtering its own share of the pixel).*`,
    '',
  ];
}

export function blendSection(d: ReportData): string[] {
  const ks = [...new Set(d.blend.map((r) => r.k))];
  const views = [...new Set(d.blend.map((r) => r.view))];
  const head = ['k', ...views.flatMap((v) => [`${v}: whole image PSNR / SSIM`, `${v}: blend region PSNR / SSIM (px)`])];
  const rows = ks.map((k) => [
    String(k),
    ...views.flatMap((v) => {
      const r = d.blend.find((x) => x.k === k && x.view === v);
      return r ? [region(r.whole), `${region(r.blend)} (${r.blend.pixels})`] : ['—', '—'];
    }),
  ]);
  return [
    '## 2. Biplanar against triplanar, k = 2 … 32',
    '',
    'The two images at the same k against each other. On axis-aligned faces (the ground, the box) both reduce to one planar fetch and agree ' +
      'exactly, so the whole-image figures are diluted; the *blend region* (object pixels whose normal is not axis-aligned) is where they can ' +
      `differ. "Visually equivalent" here: SSIM ≥ ${THRESHOLDS.equivalentSsim} and PSNR ≥ ${THRESHOLDS.equivalentPsnrDb} dB in the blend region.`,
    '',
    ...table(head, rows),
    '',
    '![biplanar k=8](report/biplanar-orbit.png) ![biplanar vs triplanar, k=8, diff](report/biplanar-vs-triplanar-diff.png)',
    '',
    '*Left: biplanar, k = 8. Right: `view=diff`, |biplanar − triplanar| × 8 at k = 8.*',
    '',
    ...weightsPart(d),
  ];
}

function weightsPart(d: ReportData): string[] {
  const w = d.weights;
  return [
    '### The blend weights (claim 4)',
    '',
    `At k = ${w.k}, in \`view=weights\` (the weight of each axis plane as r, g, b): on the ${w.aligned} axis-aligned pixels of the orbit view ` +
      `${pct(w.alignedPure, w.aligned)} show one plane at weight 1, and biplanar differs from one planar fetch there by at most ${w.alignedMaxDiff} levels. ` +
      `At the 8 exact cube diagonals the weights are finite and sum to 1 (${w.diagonals.map((x) => `k = ${x.k}: ${x.ok}/8`).join(', ')}). ` +
      `Between neighbouring sphere pixels of the seam view, the weights step by up to ${w.stepMajor}/255 across a major-axis switch ` +
      `(${w.jumpsMajor} of ${w.pairsMajor} pairs ≥ ${THRESHOLDS.weightJump}) and ${w.stepMedian}/255 across a median switch (${w.jumpsMedian} of ` +
      `${w.pairsMedian}). ${jumpPlace(w)}Triplanar's weights over the same pairs step by at most ${w.stepTriplanar}/255.`,
    '',
    '![biplanar weights, seam view](report/biplanar-weights-seam.png) ![triplanar weights, seam view](report/triplanar-weights-seam.png)',
    '',
    '*`view=weights`, seam view, k = 8: left biplanar, right triplanar.*',
    '',
    ...adaptivePart(d),
    ...normalsPart(d),
  ];
}

function normalsPart(d: ReportData): string[] {
  const n = d.normals;
  if (!n) return [];
  const faces = ['+x', '−x', '+y', '−y', '+z', '−z'];
  const planar = (t: string): number => n.rows.find((r) => r.technique === t && r.method === 'whiteout')?.flatDeg ?? NaN;
  return [
    '### Normal maps on triplanar and biplanar (`normals`)',
    '',
    `The stones normal map (iChannel1, from the stones' own height field) projected with each plane's frame; per plane blended with the surface normal ` +
      `after Golus (2017): \`naive\` puts the tangent normal on the plane's axes without the blend and the axis-sign fix; \`udn\`, \`whiteout\`, \`rnm\` with both. ` +
      `Orbit view at ${n.cameras.join(' and ')} (the second sees the negative faces), k = 8, light azimuth ${n.light}°, all read from \`view=normals\`. ` +
      `*Planar*: largest channel difference (of 255) to plain planar normal mapping of the face (probe \`planar-normal-reference\`; for UDN its own planar form ` +
      `(t.x, t.y, 1)) on the exactly axis-aligned pixels, and how many differ by more than 1; *wrong side*: share of the negative (positive) face pixels where ` +
      `n·L has the other sign than RNM's; *unit*, *hemisphere*: share of textured pixels with |n| within 0.02 of 1 and within 90° of the geometric normal; ` +
      `*relief*: mean angle between mapped and geometric normal on object pixels away from the axes, over the same on the axis faces with planar mapping. ` +
      `The scene shows no −y face (the box stands on the ground), so *six faces* draws all six directions without the scene (probe \`normal-faces\`, ` +
      `${n.rows[0]?.axisPixels ?? 0} pixels per face): the largest difference to planar mapping of each face, +x −x +y −y +z −z.`,
    '',
    ...table(
      ['technique', 'normals', ...faces.filter((_, i) => i !== 3).map((f) => `planar ${f}`), 'six faces', 'wrong side − / +', 'unit', 'hemisphere', 'relief'],
      n.rows.map((r) => [
        r.technique,
        r.method,
        ...[0, 1, 2, 4, 5].map((f) => `${r.faceMaxDiff[f]} (${r.faceOver[f]}/${r.facePixels[f]})`),
        (r.axisMaxDiff ?? []).join(' '),
        `${pct(r.negWrongShare, 1)} / ${pct(r.posWrongShare, 1)}`,
        pct(r.unitShare, 1),
        pct(r.hemisphereShare, 1),
        f2(r.steepDeg / planar(r.technique)),
      ]),
    ),
    '',
  ];
}

function adaptivePart(d: ReportData): string[] {
  const a = d.adaptive;
  if (!a) return [];
  return [
    '### biplanar-adaptive: three planes near the cube diagonals (claim 4, second row)',
    '',
    `\`biplanar-adaptive\` (k = ${a.k}) mixes biplanar's weights into triplanar's within ${a.zone}° of each cube diagonal (the angle between |n| and (1,1,1); ` +
      `\`1 - smoothstep(zone/2, zone, angle)\`) and fetches the third plane, with \`textureGrad\` in a branch, only there. Orbit view: ${f2(a.fetches.mean)} fetches per ` +
      `textured pixel (max ${a.fetches.max}). On the ${a.near.adaptive.pairs} neighbouring sphere pixel pairs of the seam view within ${a.zone}° of a diagonal the ` +
      `weights step by at most ${a.near.adaptive.max}/255 (${a.near.adaptive.jumps} pairs ≥ ${THRESHOLDS.weightJump}); biplanar over the same pairs ` +
      `${a.near.biplanar.max}/255 (${a.near.biplanar.jumps}), triplanar ${a.near.triplanar.max}/255. Against triplanar over claim 2's blend region: orbit SSIM ` +
      `${f3(a.blendOrbit.ssim)} / ${f2(a.blendOrbit.psnr)} dB, seam ${f3(a.blendSeam.ssim)} / ${f2(a.blendSeam.psnr)} dB; over the ${a.zoneOrbit.pixels} orbit-view ` +
      `pixels inside the zone ${f3(a.zoneOrbit.ssim)} / ${f2(a.zoneOrbit.psnr)} dB.`,
    '',
    '![biplanar-adaptive weights, seam view](report/biplanar-adaptive-weights-seam.png) ![biplanar-adaptive fetches, seam view](report/biplanar-adaptive-fetches-seam.png)',
    '',
    '*Seam view, k = 8: left `view=weights`, right `view=fetches` (the third plane is paid inside the lighter disc).*',
    '',
  ];
}

export function gradientsSection(d: ReportData): string[] {
  const g = d.gradients;
  return [
    '## 3. `gradients`: texture() against textureGrad(), near the seams',
    '',
    'Seam view, biplanar planes at k = 8. `lookup=texture` lets the hardware derive the mip level from the plane coordinate, which jumps where ' +
      'the projection axis flips; `lookup=grad` passes derivatives of the continuous position: `hardware` (dFdx of the hit, so the two lookups ' +
      'differ only in what they differentiate) or `analytic` (ray differentials, the default). All against the same reference (PSNR dB / SSIM):',
    '',
    ...table(
      ['lookup', 'derivatives', 'whole image', `near the seams (${g.rows[0]?.seams.pixels ?? 0} px)`, `elsewhere (${g.rows[0]?.elsewhere.pixels ?? 0} px)`],
      g.rows.map((r) => [r.lookup, r.derivatives, region(r.whole), region(r.seams), region(r.elsewhere)]),
    ),
    '',
    `With the same hardware derivatives, texture() and textureGrad() differ by more than 4 levels on ${g.differ} pixels, ${pct(g.differOnSwitch, g.differ)} ` +
      `of them within 1 px of a 2×2 quad whose pixels use different planes (on one object, or across a silhouette where the planes change too). ` +
      `On the ${g.majorSwitch} pixels where the major axis flips inside a 2×2 quad, texture() samples ≥ 2 mip levels coarser than textureGrad() on ` +
      `${pct(g.coarser, g.majorSwitch)}: the jump makes the implicit derivative huge, so the seam is a line of *coarse* (blurred) texels.`,
    '',
    '![gradients lookup=texture, view=mip](report/gradients-texture-mip.png) ![gradients lookup=grad, view=mip](report/gradients-grad-mip.png)',
    '',
    '*`view=mip` (each mip level one flat colour): left `lookup=texture`, the seam lines; right `lookup=grad`.*',
    '',
  ];
}

export function rayDiffSection(d: ReportData): string[] {
  const r = d.rayDiff;
  return [
    '## 4. `ray-differentials`: hardware against quad against analytic, near the silhouettes',
    '',
    'Orbit view, `left=same`, biplanar objects and planar ground. `hardware` = dFdx of the hit position; `quad` = the seed\'s neighbour rays ' +
      '`rd + dFdx(rd)` on the tangent plane; `analytic` = neighbour rays from the camera for pixels x+1 and y+1 on the tangent plane; `cone` = the pixel\'s ray cone ' +
      '(spread angle of the centre pixel, scaled by cos θ off the view axis; width = spread × distance) projected on the tangent plane as an ellipse whose diameters are the ' +
      'derivatives (Akenine-Möller et al., JCGT 10(1), 2021). *Cost*: GPU median per frame and its ratio over the untextured scene timed beside it ' +
      '(SwiftShader, noisy under load). PSNR dB / SSIM ' +
      `against the reference; *wrong mip*: pixels whose level in \`view=mip\` is more than 1 level off the supersampled-footprint reference ` +
      `(the \`ray-differentials-reference\` probe of e2e/mapping.spec.ts; ${r.nearPixels} pixels near silhouettes, ${r.elsewherePixels} elsewhere).`,
    '',
    ...table(
      ['derivatives', 'whole image', `near silhouettes (${r.rows[0]?.silhouettes.pixels ?? 0} px)`, `elsewhere (${r.rows[0]?.elsewhere.pixels ?? 0} px)`, 'wrong mip near / elsewhere', 'cost'],
      r.rows.map((x) => [
        x.derivatives,
        region(x.whole),
        region(x.silhouettes),
        region(x.elsewhere),
        `${x.wrongMipNear} (${pct(x.wrongMipNear, r.nearPixels)}) / ${x.wrongMipElsewhere}`,
        x.cost ? `${ms(x.cost.medianMs)} (${f2(x.cost.vsUntextured)}×)` : '—',
      ]),
    ),
    '',
    '![hardware derivatives, view=mip](report/ray-differentials-hardware-mip.png) ![analytic ray differentials, view=mip](report/ray-differentials-analytic-mip.png)',
    '',
    '*`view=mip`: left hardware derivatives (coarse outlines along every silhouette and the thin poles), right analytic ray differentials.*',
    '',
  ];
}

export function tilingSection(d: ReportData): string[] {
  const t = d.tiling;
  const rep = t.rows.find((r) => r.technique === REPEAT);
  const gpu = (s: string) => t.measurement.rows.find((r) => r.technique === s);
  const rows = t.rows.map((r) => {
    const m = gpu(r.technique);
    const broken = r.technique === REPEAT ? '—' : brokenCues(d, r.technique).join(', ') || 'none';
    return [
      r.technique,
      m ? `${f2(m.fetches.mean)} / ${m.fetches.max}` : '—',
      m ? `${ms(m.gpu.medianMs)} (${ms(m.gpu.minMs)}–${ms(m.gpu.maxMs)})` : '—',
      m?.vsOneFetch !== undefined ? f2(m.vsOneFetch) : '—',
      f3(r.cues.phase),
      f3(r.cues.grid),
      f2(r.cues.features),
      rep ? f2(r.cues.std / rep.cues.std) : '—',
      broken,
    ];
  });
  return [
    '## 5. Repetition: periodicity and cost in the top view',
    '',
    `Top view, variation = 1, one tile = ${t.lagPx} px. Three cues give a tiling away; each is measured on the luminance image:`,
    '',
    '- **phase**: normalised autocorrelation at a lag of one tile (`lab.periodicity()`, as in `e2e/tiling.spec.ts`): 1 = every tile equals its neighbour.',
    '- **grid**: the same autocorrelation of the local-contrast map (luminance std in a window of about a tenth of a tile): high when blend seams or ' +
      'contrast dips sit on the tile lattice, even if the content differs from tile to tile.',
    `- **features**: the share of 32 sampled patches (a quarter tile, half resolution) that reappear somewhere else, shifted or mirrored, with ` +
      `normalised cross-correlation ≥ 0.9: the same rock again and again. Chance level (the repeat searched away from its lattice): ${f2(t.featuresChance)}.`,
    '',
    `A cue counts as broken when a method keeps less than ${THRESHOLDS.cueKept} of the plain repeat's strength above chance. Contrast = luminance std ` +
      'over the repeat\'s (blending independent copies lowers it). GPU times are interleaved over these four only, in this view.',
    '',
    ...table(['method', 'fetches mean / max', 'GPU ms median (min–max)', '× repeat', 'phase', 'grid', 'features', 'contrast', 'cues broken'], rows),
    '',
    ...gridNote(d),
    [REPEAT, ...TILING_METHODS].map((s) => `![${s}, top view](report/top-${s}.png)`).join(' '),
    '',
    `*Top view, left to right: ${[REPEAT, ...TILING_METHODS].join(', ')}.*`,
    '',
  ];
}

/** Which method keeps the most lattice-locked structure beyond its content repetition (grid above phase). */
function gridNote(d: ReportData): string[] {
  const m = d.tiling.rows.filter((r) => r.technique !== REPEAT).sort((a, b) => b.cues.grid - b.cues.phase - (a.cues.grid - a.cues.phase))[0];
  if (!m || m.cues.grid <= m.cues.phase) return [];
  return [
    `The most grid left above its content repetition: \`${m.technique}\` (grid ${f3(m.cues.grid)} against phase ${f3(m.cues.phase)}): its tiles ` +
      'differ, but the structure of its blending stays locked to the tile lattice.',
    '',
  ];
}
