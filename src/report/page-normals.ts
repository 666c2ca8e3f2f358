// In-page measurement of the projected normal maps (triplanar and biplanar, parameter normals):
// equality with plain planar normal mapping on axis-aligned faces, naive's wrong side on the
// negative faces, unit length and the hemisphere of the geometric normal, and how much relief each
// method keeps where the surface is far from every axis. All from view=normals colours.
import type { Lab } from '../app/lab-api';
import { and, maskOf, not } from '../../e2e/images';
import { type Img, axes, probe, show } from './page-common';
import { type NormalsData, type NormalsRow, VIEWS } from './types';

export const NORMAL_METHODS = ['naive', 'udn', 'whiteout', 'rnm'] as const;
/** Two orbit views: the default sees the +x, +y, +z faces, the opposite one the -x and -z faces. */
const CAMERAS = [{ ...VIEWS.orbit }, { ...VIEWS.orbit, yaw: -145 }];

const decode = (img: Img, p: number): [number, number, number] => [0, 1, 2].map((j) => ((img.data[4 * p + j] ?? 0) / 255) * 2 - 1) as [number, number, number];
const dot = (a: readonly number[], b: readonly number[]): number => (a[0] ?? 0) * (b[0] ?? 0) + (a[1] ?? 0) * (b[1] ?? 0) + (a[2] ?? 0) * (b[2] ?? 0);
const angle = (a: readonly number[], b: readonly number[]): number => (Math.acos(Math.max(-1, Math.min(1, dot(a, b) / Math.max(Math.hypot(...a) * Math.hypot(...b), 1e-9)))) * 180) / Math.PI;

/** The movable light of lib/debug/scene-color-normal.glsl. */
function lightDir(azimuthDeg: number): [number, number, number] {
  const az = (azimuthDeg * Math.PI) / 180;
  const el = (40 * Math.PI) / 180;
  return [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
}

/** The face direction of an axis-aligned pixel: 0..5 = +x, -x, +y, -y, +z, -z (from the geometric normal). */
const face = (g: readonly number[]): number => {
  const a = g.map(Math.abs);
  const i = a[0]! > a[1]! && a[0]! > a[2]! ? 0 : a[1]! > a[2]! ? 1 : 2;
  return 2 * i + ((g[i] ?? 0) < 0 ? 1 : 0);
};

/**
 * All six face directions without the scene (probe normal-faces): for the technique's band (0
 * triplanar, 1 biplanar), the largest channel difference to plain planar normal mapping of each
 * face, how many pixels differ by more than 1/255, and the pixels per face.
 */
function axisFaces(lab: Lab, band: number, method: string): { maxDiff: number[]; over: number[]; pixels: number } {
  const img = probe(lab, 'normal-faces', { normals: method, k: 8 });
  const { width: w, height: h } = img;
  const cellH = h / 3;
  if (!Number.isInteger(cellH)) throw new Error(`normal-faces: the height ${h} is not a multiple of 3`);
  const maxDiff = [0, 0, 0, 0, 0, 0];
  const over = [0, 0, 0, 0, 0, 0];
  const count = [0, 0, 0, 0, 0, 0];
  for (let y = 0; y < cellH; y++) {
    for (let x = 0; x < w; x++) {
      const f = Math.min(Math.floor((x * 6) / w), 5);
      const p = (band * cellH + y) * w + x;
      const r = (2 * cellH + y) * w + x;
      const d = Math.max(...[0, 1, 2].map((j) => Math.abs((img.data[4 * p + j] ?? 0) - (img.data[4 * r + j] ?? 0))));
      maxDiff[f] = Math.max(maxDiff[f]!, d);
      if (d > 1) over[f]!++;
      count[f]!++;
    }
  }
  return { maxDiff, over, pixels: Math.min(...count) };
}

export async function normals(lab: Lab, slugs: readonly string[] = ['triplanar', 'biplanar']): Promise<NormalsData> {
  const rows: NormalsRow[] = [];
  let light = NaN;
  for (const slug of slugs) {
    const acc = Object.fromEntries(
      NORMAL_METHODS.map((m) => [m, { facePixels: [0, 0, 0, 0, 0, 0], faceMaxDiff: [0, 0, 0, 0, 0, 0], faceOver: [0, 0, 0, 0, 0, 0], unit: 0, hemisphere: 0, textured: 0, negWrong: 0, negPixels: 0, posWrong: 0, posPixels: 0, steepDeg: 0, steepN: 0, flatDeg: 0, flatN: 0 }]),
    );
    for (const cam of CAMERAS) {
      const geo = await show(lab, slug, { ...cam, view: 'normals', normals: 'none', k: 8 });
      light = Number(lab.state().params.light);
      const L = lightDir(light);
      const ax = axes(lab);
      const objects = maskOf(ax.id, (v) => v > 1);
      const steep = and(objects, not(ax.aligned));
      const imgs: Record<string, Img> = {};
      for (const m of NORMAL_METHODS) imgs[m] = await show(lab, slug, { ...cam, view: 'normals', normals: m, k: 8 });
      for (const m of NORMAL_METHODS) {
        const a = acc[m]!;
        const img = imgs[m]!;
        const ref = probe(lab, 'planar-normal-reference', { ...cam, normals: m, k: 8 });
        const rnm = imgs.rnm!;
        for (let p = 0; p < geo.width * geo.height; p++) {
          if (!ax.textured[p]) continue;
          const g = decode(geo, p);
          const n = decode(img, p);
          a.textured++;
          if (Math.abs(Math.hypot(...n) - 1) <= 0.02) a.unit++;
          if (dot(n, g) > 0) a.hemisphere++;
          if (ax.aligned[p]) {
            const f = face(g);
            // the planar comparison only where the face is aligned to within a colour level: at
            // 0.9999 the in-plane components (up to 0.014) rightly move every blended normal by 2/255
            if (ax.exact[p]) a.facePixels[f]!++;
            const d = ax.exact[p] ? Math.max(...[0, 1, 2].map((j) => Math.abs((img.data[4 * p + j] ?? 0) - (ref.data[4 * p + j] ?? 0)))) : 0;
            a.faceMaxDiff[f] = Math.max(a.faceMaxDiff[f]!, d);
            if (d > 1) a.faceOver[f]!++;
            // lit from the wrong side: n.L has the other sign than the fixed (RNM) normal's
            const wrong = Math.sign(dot(n, L)) !== Math.sign(dot(decode(rnm, p), L)) ? 1 : 0;
            if (f % 2 === 1) {
              a.negPixels++;
              a.negWrong += wrong;
            } else {
              a.posPixels++;
              a.posWrong += wrong;
            }
            a.flatDeg += angle(n, g);
            a.flatN++;
          } else if (steep[p]) {
            a.steepDeg += angle(n, g);
            a.steepN++;
          }
        }
      }
    }
    const band = slug === 'triplanar' ? 0 : 1;
    for (const m of NORMAL_METHODS) {
      const a = acc[m]!;
      const six = axisFaces(lab, band, m);
      rows.push({
        axisMaxDiff: six.maxDiff,
        axisOver: six.over,
        axisPixels: six.pixels,
        technique: slug,
        method: m,
        facePixels: a.facePixels,
        faceMaxDiff: a.faceMaxDiff,
        faceOver: a.faceOver,
        unitShare: a.unit / Math.max(a.textured, 1),
        hemisphereShare: a.hemisphere / Math.max(a.textured, 1),
        textured: a.textured,
        negWrongShare: a.negWrong / Math.max(a.negPixels, 1),
        negPixels: a.negPixels,
        posWrongShare: a.posWrong / Math.max(a.posPixels, 1),
        steepDeg: a.steepDeg / Math.max(a.steepN, 1),
        flatDeg: a.flatDeg / Math.max(a.flatN, 1),
      });
    }
  }
  // every row's detail is judged against planar mapping on the axis faces: whiteout's aligned-face figure
  return { light, rows, cameras: CAMERAS.map((c) => `yaw ${c.yaw}`) };
}
