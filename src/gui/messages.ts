// Error overlay (file:line: message, next to the canvas), warnings banner and the fatal message.
// Everything is set as text, never as HTML: messages may quote user input.
import type { SourceError } from '../shaders/includes';

/** The error list over the canvas; with `open`, each error's file:line opens that line in the editor. */
export function showErrors(el: HTMLElement, errors: readonly SourceError[], open?: (e: SourceError) => void): void {
  el.replaceChildren();
  el.hidden = errors.length === 0;
  if (errors.length === 0) return;
  const head = document.createElement('div');
  head.className = 'head';
  head.textContent = `Shader error — the last good program keeps running`;
  el.append(head);
  for (const e of errors.slice(0, 12)) {
    const row = document.createElement('div');
    row.className = 'error';
    const where = document.createElement(open ? 'button' : 'span');
    where.className = 'where';
    where.textContent = `${e.file}:${e.line}`;
    if (open) {
      where.title = 'show this line in the code editor';
      where.addEventListener('click', () => open(e));
    }
    row.append(where, document.createTextNode(` ${e.message}`));
    el.append(row);
  }
}

export function showWarnings(el: HTMLElement, warnings: readonly string[], dismiss: () => void): void {
  el.replaceChildren();
  el.hidden = warnings.length === 0;
  if (warnings.length === 0) return;
  for (const w of warnings) {
    const row = document.createElement('div');
    row.className = 'warning';
    row.textContent = `⚠ ${w}`;
    el.append(row);
  }
  const btn = document.createElement('button');
  btn.textContent = 'dismiss';
  btn.addEventListener('click', dismiss);
  el.append(btn);
}

export function showFatal(el: HTMLElement, title: string, detail: string): void {
  const h = document.createElement('h1');
  h.textContent = title;
  const p = document.createElement('p');
  p.textContent = detail;
  el.replaceChildren(h, p);
  el.hidden = false;
}
