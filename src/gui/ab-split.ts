// The A/B split's overlay: a label per side and a divider the user drags. Dragging only moves the
// scissor line (app.setSplit): nothing recompiles.
import type { App } from '../app/app';

export function createSplitOverlay(viewport: HTMLElement, canvas: HTMLCanvasElement, app: App): () => void {
  const labelA = document.createElement('div');
  labelA.className = 'ab-label a';
  const labelB = document.createElement('div');
  labelB.className = 'ab-label b';
  const divider = document.createElement('div');
  divider.className = 'ab-divider';
  divider.title = 'drag to move the divider';
  viewport.append(labelA, labelB, divider);

  const update = (): void => {
    const b = app.compositor.compare;
    const on = b !== undefined && app.params.quality !== 'reference' && app.params.quality !== 'brute';
    const diff = on && app.params.view === 'diff';
    labelA.hidden = labelB.hidden = !on;
    divider.hidden = !on || diff;
    if (!on || !b) return;
    const r = canvas.getBoundingClientRect();
    const v = viewport.getBoundingClientRect();
    const x = r.left - v.left + app.compositor.split * r.width;
    labelA.textContent = diff ? `|A − B| × ${String(app.params.gain)}   A: ${app.tech.title}   B: ${b.title}` : `A: ${app.tech.title}`;
    labelB.textContent = `B: ${b.title}`;
    labelB.hidden = diff;
    labelA.style.left = `${r.left - v.left + 8}px`;
    labelA.style.top = labelB.style.top = `${r.top - v.top + r.height - 28}px`;
    labelB.style.left = `${x + 8}px`;
    // each label stays on its own side of the divider
    labelA.style.maxWidth = diff ? `${r.width - 16}px` : `${Math.max(40, app.compositor.split * r.width - 16)}px`;
    labelB.style.maxWidth = `${Math.max(40, (1 - app.compositor.split) * r.width - 16)}px`;
    divider.style.left = `${x - 3}px`;
    divider.style.top = `${r.top - v.top}px`;
    divider.style.height = `${r.height}px`;
  };

  divider.addEventListener('pointerdown', (e) => {
    divider.setPointerCapture(e.pointerId);
    e.stopPropagation();
  });
  divider.addEventListener('pointermove', (e) => {
    if (!divider.hasPointerCapture(e.pointerId)) return;
    const r = canvas.getBoundingClientRect();
    app.setSplit(Math.min(1, Math.max(0, (e.clientX - r.left) / r.width))); // its state event moves the overlay
  });
  divider.addEventListener('pointerup', (e) => divider.releasePointerCapture(e.pointerId));
  window.addEventListener('resize', update);
  update();
  return update;
}
