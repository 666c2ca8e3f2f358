// The A/B split's overlay: a label per side and a divider the user drags. Dragging only moves the
// scissor line (app.setSplit): nothing recompiles. The labels live in their own row of the overlay
// column (#ab-labels), so they take their turn with the status line, warnings and tables instead of
// covering them; inside that row each label sits on its side of the divider.
import type { App } from '../app/app';
import { referenceMode } from '../app/reference';
import { labelSpans } from './ab-label-spans';

export function createSplitOverlay(viewport: HTMLElement, canvas: HTMLCanvasElement, app: App): () => void {
  const row = document.getElementById('ab-labels') ?? viewport;
  const labelA = document.createElement('div');
  labelA.className = 'ab-label a';
  const labelB = document.createElement('div');
  labelB.className = 'ab-label b';
  row.append(labelA, labelB);
  const divider = document.createElement('div');
  divider.className = 'ab-divider';
  divider.title = 'drag to move the divider';
  viewport.append(divider);

  const update = (): void => {
    const b = app.compositor.compare;
    const on = b !== undefined && referenceMode(app.params) === undefined;
    const diff = on && app.params.view === 'diff';
    // a technique that splits its own frame (ray-differentials, left=hardware): its halves' labels, no divider to drag
    const halves = on ? undefined : app.tech.halves?.(app.params);
    row.hidden = !on && !halves;
    divider.hidden = !on || diff;
    const texts = halves ?? (on && b ? [diff ? `|A − B| × ${String(app.params.gain)}   A: ${app.tech.title}   B: ${b.title}` : `A: ${app.tech.title}`, `B: ${b.title}`] : undefined);
    if (!texts) return;
    const r = canvas.getBoundingClientRect();
    [labelA.textContent, labelB.textContent] = texts;
    const box = row.getBoundingClientRect();
    const s = labelSpans({ rowLeft: box.left, rowWidth: box.width, canvasLeft: r.left, canvasWidth: r.width, split: halves ? 0.5 : diff ? 1 : app.compositor.split });
    place(labelA, s.a);
    place(labelB, diff ? undefined : s.b);
    if (halves) return;
    const v = viewport.getBoundingClientRect();
    const x = r.left - v.left + app.compositor.split * r.width;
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
  // the canvas and the label row move with the window, the editor and the panel opening or closing
  const watch = new ResizeObserver(update);
  watch.observe(canvas);
  if (row !== viewport) watch.observe(row);
  window.addEventListener('resize', update);
  update();
  return update;
}

function place(el: HTMLElement, span: { left: number; width: number } | undefined): void {
  el.hidden = !span;
  if (!span) return;
  el.style.left = `${span.left}px`;
  el.style.maxWidth = `${span.width}px`;
}
