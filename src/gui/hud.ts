// The status line over the canvas: time, frame rate, render size, technique.
import type { App } from '../app/app';

export function startHud(el: HTMLElement, app: App): void {
  const update = (): void => {
    const c = app.clock;
    const state = c.paused ? 'paused' : 'running';
    const scale = app.budget.scale < 1 ? ` (${Math.round(app.budget.scale * 100)}% while interacting)` : '';
    // whole frames shown per second; a slow frame is drawn in strips, one per animation frame
    // (none measured yet, before the second whole frame: a dash, not a misleading 0.0)
    const fps = app.shownFps <= 0 ? '–' : app.shownFps >= 10 ? app.shownFps.toFixed(0) : app.shownFps.toFixed(1);
    const strips = app.drawnStrips > 1 ? ` (in ${app.drawnStrips} strips)` : '';
    const text = `${state} · t=${c.time.toFixed(2)}s · ${fps} fps${strips} · ${app.canvas.width}×${app.canvas.height}${scale} · ${app.tech.slug}`;
    if (el.textContent !== text) el.textContent = text; // the same text set again would still repaint the page
  };
  update();
  window.setInterval(update, 250);
}
