// A complete, plausible ReportData for the report's unit tests (numbers invented, shaped like a run).
import type { Measurement, MeasureRow } from '../src/app/measure';
import type { Cues, ReportData } from '../src/report/types';

const gpu = (medianMs: number) => ({ medianMs, minMs: medianMs * 0.9, maxMs: medianMs * 1.2, draws: 21 });

function row(technique: string, fetches: number, ms: number, psnr: number, mean = fetches): MeasureRow {
  return {
    technique,
    title: technique,
    fetches: { mean, max: fetches, pixels: 100_000, nonFinite: 0 },
    gpu: gpu(ms),
    vsUntextured: ms / 20,
    vsOneFetch: ms / 40,
    reference: { psnr, ssim: 0.95, floor: { psnr: 49.5, ssim: 0.9991 } },
  };
}

function measurement(rows: MeasureRow[]): Measurement {
  return { renderer: 'ANGLE (test renderer)', method: 'timer-query', size: { width: 480, height: 270 }, view: 'shaded', time: 2, referenceN: 8, untextured: gpu(20), rows };
}

const region = (psnr: number, ssim: number, pixels = 1000) => ({ pixels, psnr, ssim });
/** A region against a reference: with its noise floor over the same pixels. */
const vsRef = (psnr: number, ssim: number, pixels = 1000, floor = 48) => ({ pixels, psnr, ssim, floor: { psnr: floor, ssim: 0.999 } });
const cues = (phase: number, grid: number, features: number, std: number): Cues => ({ phase, grid, features, std });

/** Every claim but 3 confirmed. */
export function sampleData(): ReportData {
  const tableRows = [
    row('triplanar', 3, 70, 32.05),
    row('biplanar', 2, 60, 32.04),
    row('gradients', 2, 45, 29.9),
    row('ray-differentials', 2, 52, 32.0, 1.12),
    row('tiling-repeat', 1, 40, 31.7),
    row('tiling-offset', 4, 120, 32.6),
    row('tiling-voronoi', 9, 260, 33.7),
    row('tiling-virtual', 3, 80, 29.0),
  ];
  return {
    options: { width: 480, height: 270, n: 8, draws: 21 },
    date: '2030-01-02 03:04 UTC',
    renderer: 'ANGLE (test renderer)',
    machine: { cpu: 'Test CPU 9000', cores: 2, memoryGiB: 23.5, os: 'Linux 6.0', node: '20.20.2', chromium: '156.0.1' },
    runtimeS: 123.4,
    load: { before: 1.5, after: 2.25 },
    settings: { texture: 'stones', filter: 'mipmap', aniso: 8, scale: 0.5 },
    registry: tableRows.map((r) => ({ slug: r.technique, title: r.title, fetches: r.fetches.max })),
    table: measurement(tableRows),
    tableInterior: Object.fromEntries(tableRows.map((r) => [r.technique, vsRef(30.5, 0.9412, 50_000, 51.2)])),
    referenceConvergence: { n: 8, half: 4, psnr: 49.83, ssim: 0.9987, interiorPsnr: 51.17, seconds: 19.6, refined: [{ n: 16, pixels: 1705 }, { n: 32, pixels: 182 }], float: true, brute: { psnr: 31.77, ssim: 0.9436, interiorPsnr: 31.9, seconds: 15.2 } },
    blend: [2, 4, 8, 16, 32].flatMap((k) =>
      (['orbit', 'seam'] as const).map((view) => ({ k, view, whole: region(30 + k, 0.99), blend: region(k >= 8 ? 36 + k / 4 : 25, k >= 8 ? 0.99 : 0.95, 8225) })),
    ),
    gradients: {
      view: 'seam',
      rows: [
        { lookup: 'texture', derivatives: 'implicit', whole: vsRef(22, 0.88), seams: vsRef(19.9, 0.886), elsewhere: vsRef(22.7, 0.884) },
        { lookup: 'grad', derivatives: 'hardware', whole: vsRef(22.6, 0.89), seams: vsRef(22.0, 0.914), elsewhere: vsRef(22.7, 0.889) },
        { lookup: 'grad', derivatives: 'analytic', whole: vsRef(23, 0.9), seams: vsRef(24.8, 0.945), elsewhere: vsRef(22.7, 0.895) },
      ],
      differ: 529,
      differOnSwitch: 529,
      majorSwitch: 286,
      coarser: 258,
    },
    rayDiff: {
      view: 'orbit',
      rows: [
        { derivatives: 'hardware', whole: vsRef(22.3, 0.78), silhouettes: vsRef(20.1, 0.656), elsewhere: vsRef(21.3, 0.758), wrongMipNear: 337, wrongMipElsewhere: 6 },
        { derivatives: 'quad', whole: vsRef(22.3, 0.78), silhouettes: vsRef(20.4, 0.668), elsewhere: vsRef(21.2, 0.756), wrongMipNear: 26, wrongMipElsewhere: 0 },
        { derivatives: 'analytic', whole: vsRef(22.3, 0.78), silhouettes: vsRef(20.4, 0.668), elsewhere: vsRef(21.2, 0.755), wrongMipNear: 25, wrongMipElsewhere: 0 },
      ],
      nearPixels: 1895,
      elsewherePixels: 8935,
    },
    tiling: {
      view: 'top',
      lagPx: 60,
      rows: [
        { technique: 'tiling-repeat', cues: cues(1, 0.97, 1, 40) },
        { technique: 'tiling-offset', cues: cues(0.07, 0.6, 0.9, 37) },
        { technique: 'tiling-voronoi', cues: cues(0.2, 0.1, 0.8, 37) },
        { technique: 'tiling-virtual', cues: cues(0.3, 0.2, 0.1, 39.6) },
      ],
      featuresChance: 0.05,
      measurement: measurement([row('tiling-repeat', 1, 30, NaN), row('tiling-offset', 4, 65, NaN), row('tiling-voronoi', 9, 120, NaN), row('tiling-virtual', 3, 55, NaN)].map((r) => {
        const { reference: _omit, ...rest } = r;
        return rest;
      })),
    },
    weights: {
      k: 8,
      aligned: 89_138,
      alignedPure: 89_138,
      alignedMaxDiff: 0,
      diagonals: [
        { k: 8, ok: 8, bad: 0 },
        { k: 128, ok: 8, bad: 0 },
      ],
      stepMajor: 20,
      stepMedian: 12,
      stepElsewhere: 9,
      pairsMajor: 374,
      pairsMedian: 617,
      stepTriplanar: 9,
      jumpsMajor: 0,
      jumpsMedian: 0,
      jumpsTriplanar: 0,
      jumpDegMax: 0,
      switchDegMax: 30,
    },
    images: [],
  };
}
