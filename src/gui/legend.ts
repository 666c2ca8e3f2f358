// The legend of the debug views: mip levels and their colours, the fetch heatmap scale, the
// blend-weight colours. Built from the same tables the GL code and the shaders use.
import { HEAT_MAX, HEAT_STOPS } from '../shaders/prelude';
import { mipColor, mipLevelCount, mipLevelSize } from '../mip-levels';
import type { WeightsLegend } from '../registry/common';

const PROJECTION: WeightsLegend = { title: 'projection weight', channels: ['x plane (yz)', 'y plane (zx)', 'z plane (xy)'] };

const css = (c: readonly number[], scale = 1): string =>
  `rgb(${c.map((v) => Math.round(v * scale)).join(',')})`;

function swatch(color: string, label: string): HTMLElement {
  const row = document.createElement('div');
  row.className = 'swatch';
  const box = document.createElement('span');
  box.style.background = color;
  row.append(box, document.createTextNode(label));
  return row;
}

/** What the difference and noise views need from the rest of the page to show anything of their own. */
export interface LegendContext {
  /** A technique B is chosen (view=diff shows |A − B|). */
  compare: boolean;
  /** quality is reference or brute (view=noise shows the reference's own noise). */
  reference: boolean;
}

export function showLegend(el: HTMLElement, view: string, texture: { width: number; height: number } | undefined, gain = 8, weights: WeightsLegend = PROJECTION, context: LegendContext = { compare: true, reference: true }): void {
  el.replaceChildren();
  const title = document.createElement('div');
  title.className = 'head';
  // without its other half the view shows the shaded image: say what it waits for, not a scale
  const missing = view === 'diff' && !context.compare ? 'no technique B: choose one under "compare with (B)"; meanwhile the shaded image'
    : view === 'noise' && !context.reference ? 'shown with quality = reference or brute (View folder); meanwhile the shaded image' : undefined;
  if (missing) {
    title.textContent = view === 'diff' ? 'max channel |A − B|' : 'reference noise';
    const p = document.createElement('div');
    p.textContent = missing;
    el.append(title, p);
    el.hidden = false;
    return;
  }
  if (view === 'mip' && texture) {
    title.textContent = 'mip level chosen';
    el.append(title);
    const n = Math.min(mipLevelCount(texture.width, texture.height), 12);
    for (let l = 0; l < n; l++) {
      const [w, h] = mipLevelSize(texture.width, texture.height, l);
      el.append(swatch(css(mipColor(l)), `${l}: ${w}×${h}`));
    }
  } else if (view === 'fetches') {
    title.textContent = 'texture fetches / pixel';
    el.append(title);
    for (let n = 0; n <= HEAT_MAX; n++) {
      const s = (n / HEAT_MAX) * (HEAT_STOPS.length - 1);
      const i = Math.min(Math.floor(s), HEAT_STOPS.length - 2);
      const a = HEAT_STOPS[i] ?? [0, 0, 0];
      const b = HEAT_STOPS[i + 1] ?? a;
      const f = s - i;
      el.append(swatch(css(a.map((v, j) => v + ((b[j] ?? v) - v) * f), 255), n === HEAT_MAX ? `${n} or more` : String(n)));
    }
  } else if (view === 'diff' || view === 'noise') {
    // noise: the reference's own error, |R(N/2) − R(N)|, drawn like the difference view
    title.textContent = view === 'diff' ? 'max channel |A − B|' : 'reference noise: max channel |R(N/2) − R(N)| (quality=reference or brute)';
    el.append(title);
    for (let i = 0; i < HEAT_STOPS.length; i++) {
      const v = i / (HEAT_STOPS.length - 1) / gain;
      el.append(swatch(css(HEAT_STOPS[i] ?? [0, 0, 0], 255), `${(v * 255).toFixed(1)} / 255${i === HEAT_STOPS.length - 1 ? ' or more' : ''}`));
    }
  } else if (view === 'cells' || view === 'index') {
    title.textContent = view === 'cells' ? 'tile / cell: random colour per cell' : 'virtual-pattern index';
    const p = document.createElement('div');
    p.textContent = view === 'cells' ? 'hue = the cell, thin lines = tile borders' : 'colour = which virtual variation';
    el.append(title, p);
  } else if (view === 'weights') {
    title.textContent = weights.title;
    const [r, g, b] = weights.channels;
    el.append(title, swatch('rgb(255,0,0)', r), swatch('rgb(0,255,0)', g), swatch('rgb(0,0,255)', b));
  }
  el.hidden = el.childElementCount === 0;
}
