// The bar over the canvas while a reference renders (the page's quality=reference or brute, and
// lab.reference / lab.measure): strips drawn of all, and the time left at the pace so far.
import type { ReferenceProgress } from '../app/reference';

/** "12 / 40 strips · ~18 s left" (the estimate appears after the first strip). */
export function progressText(p: Readonly<ReferenceProgress>): string {
  const eta = Number.isFinite(p.etaS) ? ` · ~${p.etaS < 10 ? p.etaS.toFixed(1) : p.etaS.toFixed(0)} s left` : '';
  return `${p.label}: ${p.strip} / ${p.strips} strips${eta}`;
}

/** Fill `el` (the bar's place among the overlays) and follow `p` at a few updates a second. */
export function startReferenceProgress(el: HTMLElement, p: Readonly<ReferenceProgress>): HTMLElement {
  el.hidden = true;
  el.setAttribute('role', 'progressbar');
  const fill = document.createElement('div');
  fill.className = 'fill';
  const text = document.createElement('div');
  text.className = 'text';
  el.replaceChildren(fill, text);
  const update = (): void => {
    el.hidden = !p.active;
    if (!p.active) return;
    const f = p.strips > 0 ? p.strip / p.strips : 0;
    fill.style.width = `${(100 * f).toFixed(1)}%`;
    el.setAttribute('aria-valuenow', String(Math.round(100 * f)));
    text.textContent = progressText(p);
  };
  update();
  window.setInterval(update, 200);
  return el;
}
