// Claim 3 under memory pressure: the bandwidth sweep of scripts/gpu/bandwidth.c (the page's shaders
// with a texture far larger than the last-level cache, from magnified to strongly minified), with
// achieved fetch rates and estimated bytes per frame against the card's peaks. Pure functions
// (tests/bandwidth-section.test.ts); numbers only from the measurements passed in, except the
// datasheet peaks below, which name their source.
import { median } from '../stats.mjs';

/**
 * Datasheet figures by card name (nvidia-smi's name). Memory bandwidth: NVIDIA's H100 Tensor Core
 * GPU datasheet (H100 SXM 3.35 TB/s HBM3, H100 PCIe 2 TB/s HBM2e) and H200 datasheet (4.8 TB/s
 * HBM3e). Texture units: 4 per SM (NVIDIA H100 Tensor Core GPU Architecture whitepaper), so the peak
 * bilinear texel rate is 4 x SMs x the card's maximum SM clock (nvidia-smi); SMs: 132 on H100 SXM
 * and H200, 114 on H100 PCIe (same whitepaper and datasheets).
 */
export const DATASHEET = [
  { match: /H200/, card: 'H200 (SXM)', memGBs: 4800, sms: 132, l2MiB: 50 },
  { match: /H100.*PCIe|H100 PCIe/, card: 'H100 PCIe', memGBs: 2000, sms: 114, l2MiB: 50 },
  { match: /H100.*HBM3|H100 SXM/, card: 'H100 SXM5 (80 GB HBM3)', memGBs: 3350, sms: 132, l2MiB: 50 },
];
export const TMU_PER_SM = 4;
/** The big texture must cost this much more than the cached one before the draw counts as memory-limited. */
export const MEMORY_LIMITED = 0.25;
export const SAME = 0.05;
export const VARIANTS = ['cached', 'cached-nomip', 'big-mip', 'big-nomip'];

/** The card and its peaks from gpu-info.txt (nvidia-smi line, the measured copy bandwidth, CUDA's SM count). */
export function cardPeaks(info = '') {
  const smi = info.split('\n').find((l) => /NVIDIA/.test(l) && /MiB/.test(l)) ?? '';
  const name = smi.split(',')[0]?.trim() ?? '';
  const mhz = Number(/(\d+) MHz/.exec(smi)?.[1] ?? NaN);
  const copy = Number(/copy bandwidth: (\d+) GB\/s/.exec(info)?.[1] ?? NaN);
  const cudaSms = Number(/, (\d+) SMs/.exec(info)?.[1] ?? NaN);
  const d = DATASHEET.find((x) => x.match.test(name));
  const sms = Number.isFinite(cudaSms) ? cudaSms : d?.sms;
  return {
    name,
    card: d?.card ?? (name || 'unknown card'),
    memGBs: d?.memGBs ?? NaN,
    copyGBs: copy,
    sms: sms ?? NaN,
    smMHz: mhz,
    texelGTs: sms && Number.isFinite(mhz) ? (TMU_PER_SM * sms * mhz) / 1e3 : NaN,
    l2MiB: d?.l2MiB ?? NaN,
  };
}

/**
 * The mip level the filter used, per technique, extended to scales where it clamps to the base
 * level (magnified) or the top: level = a + log2(scale), a fitted where the read-out is inside.
 */
export function levelFit(points, levels) {
  const inside = points.filter((p) => p.lodBaseFraction < 0.05 && p.lodMean > 0.3 && p.lodMean < levels - 1.5);
  if (inside.length === 0) return null;
  return median(inside.map((p) => p.lodMean - Math.log2(p.scale)));
}

/**
 * Estimated bytes the texture unit must bring in per fetch, beyond what neighbouring pixels share.
 * With mips the level is chosen so a pixel covers about one texel: 4 B, plus a quarter of that from
 * the next level of the trilinear pair (4 B x 1.25); magnified (level < 0) 4^level of it. Without
 * mips, minified pixels land rho = 2^level texels apart: 4 rho^2 B until every fetch needs its own
 * 32-byte sector (the smallest unit memory moves). Isotropic: 8x anisotropy can take more taps.
 */
export function bytesPerFetch(variant, level) {
  if (variant.startsWith('cached')) return 0; // 1.3 MiB: stays in L2 after the first frame
  const cover = 4 ** Math.min(0, level);
  if (variant === 'big-mip') return 4 * 1.25 * cover;
  return Math.min(32, 4 * 4 ** level);
}

/**
 * The page's program with its debug read-outs compiled in (`define`: the app's INSTRUMENT_DEFINE),
 * for the sweep's u_probe fetch count: the define right after `#version`, before any `#ifdef` of it.
 */
export function instrumented(source, define) {
  if (!/^#version[^\n]*\n/.test(source)) throw new Error('instrumented: the source does not start with #version');
  return source.replace(/^#version[^\n]*\n/, (v) => `${v}${define}\n`);
}

/** A fetch count read back by bandwidth.c: negative where the sweep had no instrumented program. */
const count = (x) => (Number.isFinite(x) && x >= 0 ? x : NaN);

/** runs: one array of parsed JSON lines per bw-*.jsonl (header first); info: gpu-info.txt. */
export function bandwidthSummary(runs, info = '') {
  const peaks = cardPeaks(info);
  const sweeps = [];
  for (const lines of runs) {
    const head = lines.find((l) => l.texSize !== undefined);
    if (!head) continue;
    const calib = {};
    for (const c of lines.filter((l) => l.calib)) {
      const ms = median(c.ms);
      calib[c.calib] = { ms, fetchesPerS: c.fetchesPerDraw / (ms / 1e3), bytesPerS: c.bytesPerDraw / (ms / 1e3) };
    }
    const base = {};
    for (const l of lines.filter((x) => x.technique === 'untextured' && Array.isArray(x.ms))) base[l.scale] = median(l.ms);
    const pts = lines.filter((l) => l.technique && l.technique !== 'untextured' && Array.isArray(l.ms) && l.ms.length > 0);
    const techs = [...new Set(pts.map((p) => p.technique))];
    const scales = [...new Set(pts.map((p) => p.scale))].sort((a, b) => a - b);
    const rows = [];
    for (const t of techs) {
      const mine = pts.filter((p) => p.technique === t);
      const a = levelFit(mine.filter((p) => p.variant === 'big-mip'), head.levels);
      for (const s of scales) {
        const at = (v) => mine.find((p) => p.scale === s && p.variant === v);
        const c = at('cached');
        const row = { technique: t, scale: s, level: a === null ? NaN : a + Math.log2(s), lodMean: c?.lodMean, fetches: count(c?.fetches), textured: count(c?.textured), untexturedMs: base[s] ?? NaN, v: {} };
        for (const v of VARIANTS) {
          const p = at(v);
          if (!p) continue;
          const ms = median(p.ms);
          const fetches = count(p.fetches);
          const bytes = fetches * bytesPerFetch(v, row.level);
          // against the cached texture sampled the same way (with mips / base level only)
          const ref = v === 'big-nomip' ? at('cached-nomip') : v === 'big-mip' ? c : undefined;
          row.v[v] = { ms, fetchesPerS: fetches / (ms / 1e3), bytes, bytesPerS: bytes / (ms / 1e3), memoryCost: ref ? ms / median(ref.ms) - 1 : NaN };
        }
        // with mips, the cached 512² texture is magnified below this level: bilinear only, a lighter
        // filter than the big texture's trilinear, so the memory cost there is not memory alone
        row.filterMatches = { 'big-mip': row.level >= Math.log2(head.texSize / head.smallSize), 'big-nomip': true };
        rows.push(row);
      }
    }
    sweeps.push({ width: head.width, height: head.height, texSize: head.texSize, levels: head.levels, texBytes: head.texBytes, smallSize: head.smallSize, calib, scales, rows });
  }
  sweeps.sort((x, y) => x.width * x.texSize - y.width * y.texSize);
  return { peaks, sweeps, claim3: claim3UnderPressure(sweeps, peaks) };
}

const pct = (x) => (Number.isFinite(x) ? `${x >= 0 ? '+' : ''}${(x * 100).toFixed(0)}%` : '—');

/**
 * Claim 3 where the texture really comes from memory: every (sweep, scale, variant) at which
 * triplanar's draw costs at least MEMORY_LIMITED more with the big texture than with the cached one.
 */
export function claim3UnderPressure(sweeps, peaks = {}) {
  const cases = [];
  for (const sw of sweeps) {
    for (const s of sw.scales) {
      const tri = sw.rows.find((r) => r.technique === 'triplanar' && r.scale === s);
      const bi = sw.rows.find((r) => r.technique === 'biplanar' && r.scale === s);
      if (!tri || !bi) continue;
      for (const v of VARIANTS) {
        const t = tri.v[v];
        const b = bi.v[v];
        if (!t || !b) continue;
        const u = tri.untexturedMs;
        cases.push({
          sweep: `${sw.width}x${sw.height}, ${sw.texSize}²`, scale: s, variant: v, level: tri.level,
          triMs: t.ms, biMs: b.ms, d: b.ms / t.ms - 1, dTex: Number.isFinite(u) ? (b.ms - u) / (t.ms - u) - 1 : NaN,
          memoryCost: t.memoryCost, filterMatches: tri.filterMatches[v] ?? false,
          limited: v.startsWith('big') && (tri.filterMatches[v] ?? false) && t.memoryCost >= MEMORY_LIMITED,
          triGBs: t.bytesPerS / 1e9,
        });
      }
    }
  }
  const limited = cases.filter((c) => c.limited);
  const worst = cases.filter((c) => c.variant.startsWith('big') && c.filterMatches).sort((a, b) => b.memoryCost - a.memoryCost)[0];
  let verdict;
  if (cases.length === 0) verdict = 'not measured: no sweep with both triplanar and biplanar';
  else if (limited.length === 0) {
    verdict = `never memory-limited: the big texture costs triplanar at most ${pct(worst?.memoryCost)} over the cached one (${worst?.sweep}, scale ${worst?.scale}, ${worst?.variant}); the claim's condition does not arise with these textures`;
    // what the big texture does to biplanar's lead where it costs triplanar the most
    const cachedTwin = worst && cases.find((c) => c.sweep === worst.sweep && c.scale === worst.scale && c.variant === (worst.variant === 'big-mip' ? 'cached' : 'cached-nomip'));
    const lead = cachedTwin ? `; where the big texture costs triplanar most, biplanar's lead over triplanar is ${pct(cachedTwin.d)} with the cached texture and ${pct(worst.d)} with the big one` : '';
    // why not, where the sweep's own calibration shows it: a draw cannot stream near the card's peak
    const stream = Math.max(...sweeps.map((sw) => sw.calib?.stream?.bytesPerS ?? NaN).filter(Number.isFinite));
    if (Number.isFinite(stream) && Number.isFinite(peaks.memGBs) && stream / 1e9 < 0.25 * peaks.memGBs) {
      verdict += `: a draw on this card streams at most ${(stream / 1e9).toFixed(0)} GB/s (texelFetch calibration, ${((100 * stream) / 1e9 / peaks.memGBs).toFixed(0)}% of its ${peaks.memGBs} GB/s), so its fragment work is limited elsewhere long before memory`;
    }
    verdict += lead;
  } else {
    const faster = limited.every((c) => c.d < -SAME);
    const slower = limited.every((c) => c.d > SAME);
    verdict = faster
      ? `confirmed where memory-limited: biplanar is faster in all ${limited.length} memory-limited cases`
      : slower
        ? `contradicted where memory-limited: biplanar is slower in all ${limited.length} memory-limited cases`
        : `mixed where memory-limited: biplanar faster in ${limited.filter((c) => c.d < -SAME).length} of ${limited.length} memory-limited cases`;
  }
  return { cases, limited, verdict };
}

const f = (v, d = 2) => (Number.isFinite(v) ? v.toFixed(d) : '—');
const ms = (v) => (Number.isFinite(v) ? (v < 1 ? v.toFixed(3) : v.toFixed(2)) : '—');
const VAR = { cached: 'cached 512², mips', 'cached-nomip': 'cached 512², no mips', 'big-mip': 'big, mips', 'big-nomip': 'big, no mips' };

export function renderBandwidth(b) {
  if (!b || b.sweeps.length === 0) return [];
  const p = b.peaks;
  const out = [
    '### Claim 3 under memory pressure: the bandwidth sweep',
    '',
    `\`scripts/gpu/bandwidth.c\` draws the page's triplanar, biplanar and repetition shaders (same sources, uniforms and view as above) with their texture replaced by a hashed, incompressible RGBA8 texture generated on the GPU machine, at \`u_scale\` (repeats per world unit; the page's default is 0.5 with a 512² texture) from magnified to strongly minified, in four variants interleaved in every round: **cached** (a 512² texture, 1.3 MiB, stays in L2) with mips and with its base level only, **big, mips** (the big texture with its full mip chain, trilinear + 8× anisotropy, as the page samples), **big, no mips** (its base level only: the worst case for memory traffic). *Memory cost* is the big texture's draw time over the cached one's sampled the same way, at the same scale: the only difference is where the texels come from (with mips, where the cached texture is magnified, level < log2(size/512), it is filtered more cheaply, so such rows do not count as memory-limited). *Level* is the mip level the filter used (read back through the mip view with a texture whose levels are flat grey; fitted as level = a + log2(scale) where it clamps). Bytes per frame are an **estimate** (\`bytesPerFetch\` in \`scripts/gpu/bandwidth-section.mjs\`: 5 B per fetch with mips when minified, ×4^level magnified; without mips min(4·4^level, 32 B sector) per fetch; isotropic, so 8× anisotropy can need more); fetches per frame are the shaders' exact \`u_probe\` read-out.`,
    '',
    `Card (nvidia-smi): **${p.name || 'unknown'}** → ${p.card}. Peaks: memory bandwidth ${f(p.memGBs, 0)} GB/s (NVIDIA datasheet), measured copy bandwidth ${f(p.copyGBs, 0)} GB/s (4 GiB device-to-device, read + write); bilinear texel rate ${f(p.texelGTs, 0)} GT/s (${TMU_PER_SM} texture units × ${f(p.sms, 0)} SMs × ${f(p.smMHz, 0)} MHz; texture units per SM from NVIDIA's H100 architecture whitepaper); L2 ${f(p.l2MiB, 0)} MiB.`,
    '',
  ];
  for (const sw of b.sweeps) {
    const cal = sw.calib;
    out.push(
      `#### ${sw.width}×${sw.height}, ${sw.texSize}² texture (${f(sw.texBytes / 2 ** 20, 0)} MiB with mips, ${sw.levels} levels)`,
      '',
      `Calibration in the same run: 16 fetches per pixel from a 64² texture: **${f(cal['peak-fetch']?.fetchesPerS / 1e9, 0)} G fetches/s** (${f((100 * cal['peak-fetch']?.fetchesPerS) / 1e9 / p.texelGTs, 0)}% of the peak texel rate of all its SMs); texelFetch streaming the base level once per draw: **${f(cal.stream?.bytesPerS / 1e9, 0)} GB/s** (${f((100 * cal.stream?.bytesPerS) / 1e9 / p.memGBs, 0)}% of the datasheet bandwidth).`,
      '',
      '| technique | scale | level | fetches/frame | ms: cached · cached no mips · big mips · big no mips | memory cost: mips · no mips | G fetches/s: mips · no mips | est. MB/frame: mips · no mips | est. GB/s: mips · no mips |',
      '| --- | --- | --- | --- | --- | --- | --- | --- | --- |',
    );
    for (const r of sw.rows) {
      const c = r.v.cached;
      const cn = r.v['cached-nomip'];
      const m = r.v['big-mip'];
      const n = r.v['big-nomip'];
      out.push(
        `| ${r.technique} | ${r.scale} | ${f(r.level, 1)} | ${f(r.fetches / 1e6, 2)} M | ${ms(c?.ms)} · ${ms(cn?.ms)} · ${ms(m?.ms)} · ${ms(n?.ms)} | ${pct(m?.memoryCost)}${r.filterMatches['big-mip'] ? '' : '*'} · ${pct(n?.memoryCost)} | ${f(m?.fetchesPerS / 1e9, 1)} · ${f(n?.fetchesPerS / 1e9, 1)} | ${f(m?.bytes / 1e6, 1)} · ${f(n?.bytes / 1e6, 1)} | ${f(m?.bytesPerS / 1e9, 0)} · ${f(n?.bytesPerS / 1e9, 0)} |`,
      );
    }
    out.push('*: the cached texture is magnified there (lighter filter): not memory alone.', '');
  }
  out.push('**Biplanar against triplanar per case** (memory-limited: triplanar\'s memory cost ≥ ' + `${MEMORY_LIMITED * 100}%):`, '', '| sweep | scale | variant | triplanar ms | biplanar ms | biplanar vs triplanar | texturing cost alone | triplanar memory cost | memory-limited |', '| --- | --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const c of b.claim3.cases) out.push(`| ${c.sweep} | ${c.scale} | ${VAR[c.variant]} | ${ms(c.triMs)} | ${ms(c.biMs)} | ${pct(c.d)} | ${pct(c.dTex)} | ${c.variant.startsWith('cached') ? '—' : `${pct(c.memoryCost)}${c.filterMatches ? '' : '*'}`} | ${c.limited ? 'yes' : 'no'} |`);
  out.push('', `**Claim 3 under memory pressure: ${b.claim3.verdict}.**`, '');
  return out;
}
