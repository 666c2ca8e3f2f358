// The measurement table in the page, with "copy as Markdown". Text only, never HTML.
import type { Measurement } from '../app/measure';
import { MEASURE_HEADER, measureMarkdown, measureNotes, measureRows } from '../metrics/measure-table';
import { copyText } from './dialogs';

export function showMeasurement(el: HTMLElement, m: Measurement | string): void {
  el.replaceChildren();
  el.hidden = false;
  delete el.dataset.untilCompiled; // set again by the caller for a refusal that a fixed compile ends
  const close = document.createElement('button');
  close.textContent = 'close';
  close.addEventListener('click', () => (el.hidden = true));
  if (typeof m === 'string') {
    const p = document.createElement('div');
    p.className = 'note';
    p.textContent = m;
    el.append(p, close);
    return;
  }
  const table = document.createElement('table');
  const head = table.createTHead().insertRow();
  for (const h of MEASURE_HEADER) {
    const th = document.createElement('th');
    th.textContent = h;
    head.append(th);
  }
  const body = table.createTBody();
  for (const r of measureRows(m)) {
    const tr = body.insertRow();
    for (const c of r) tr.insertCell().textContent = c;
  }
  const notes = document.createElement('div');
  notes.className = 'note';
  notes.textContent = measureNotes(m).join('\n');
  const copy = document.createElement('button');
  copy.textContent = 'copy as Markdown';
  copy.addEventListener('click', () => void copyText('Measurement (Markdown)', measureMarkdown(m)));
  el.append(table, notes, copy, close);
}
