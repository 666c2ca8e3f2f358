// The progress box of a long capture (a big screenshot, a recording): what is being made, frames
// or tiles done, the time left, and cancel. Text only, never HTML.
import { button } from './dom';

export interface Progress {
  update(done: number, total: number, etaMs?: number): void;
  /** A line under the bar, e.g. which encoder makes the file. */
  say(line: string): void;
  close(): void;
}

export function showProgress(el: HTMLElement, what: string, cancel: () => void, note = ''): Progress {
  const head = document.createElement('div');
  head.className = 'head';
  head.textContent = what;
  const bar = document.createElement('progress');
  bar.max = 1;
  bar.value = 0;
  const text = document.createElement('div');
  text.className = 'count';
  const said = document.createElement('div');
  said.className = 'encoder';
  said.hidden = true;
  const noteEl = document.createElement('div');
  noteEl.className = 'note';
  noteEl.textContent = note;
  el.replaceChildren(head, bar, text, said, ...(note ? [noteEl] : []), button('cancel', 'stop now; nothing is downloaded', cancel));
  el.hidden = false;
  return {
    update(done, total, etaMs) {
      bar.max = total;
      bar.value = done;
      const left = etaMs === undefined ? '' : ` · about ${Math.ceil(etaMs / 1000)} s left`;
      text.textContent = `${done} / ${total}${left}`;
    },
    say(line) {
      said.textContent = line;
      said.hidden = false;
    },
    close() {
      el.hidden = true;
      el.replaceChildren();
    },
  };
}
