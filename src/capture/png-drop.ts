// A dropped or opened image file: a PNG the lab saved reopens its view (the page navigates to the
// saved link's query and fragment on this page's own address); a PNG whose saved view fails the
// checks is refused with the reason; any other image goes to the texture loader as before.
import { savedView } from './view-link';

export type Opened = 'view' | 'texture' | 'refused';

/** Navigate to the saved view; a link that differs only in its fragment still reloads the page. */
export function reopen(search: string, hash: string): void {
  const url = `${window.location.pathname}${search}${hash}`;
  const same = url.split('#')[0] === `${window.location.pathname}${window.location.search}`;
  window.location.assign(url);
  if (same) window.location.reload();
}

export async function openImageFile(file: Blob, asTexture: (png: boolean) => void, warn: (m: string) => void, go: typeof reopen = reopen): Promise<Opened> {
  let bytes: Uint8Array;
  try {
    bytes = new Uint8Array(await file.arrayBuffer());
  } catch (e) {
    warn(`could not read the file: ${(e as Error).message}`);
    return 'refused';
  }
  const v = savedView(bytes);
  if (v.ok === 'none') {
    asTexture(v.png);
    return 'texture';
  }
  if (v.ok === false) {
    warn(v.message);
    return 'refused';
  }
  go(v.search, v.hash);
  return 'view';
}

/**
 * Files dropped anywhere on the page outside the canvas (which has its own handler) and the code
 * editor (which takes dropped text): `open` gets the first file.
 */
export function watchPageDrops(open: (f: File) => void): void {
  const outside = (e: DragEvent): boolean => !e.defaultPrevented && !(e.target as Element | null)?.closest?.('.cm-editor, #view');
  window.addEventListener('dragover', (e) => {
    if (outside(e) && e.dataTransfer?.types.includes('Files')) e.preventDefault();
  });
  window.addEventListener('drop', (e) => {
    if (!outside(e)) return;
    const f = e.dataTransfer?.files[0];
    if (!f) return;
    e.preventDefault();
    open(f);
  });
}

/** A file picker that exists only while it is open (the page keeps one permanent input, for textures). */
export function pickFile(accept: string, onFile: (f: File) => void): void {
  const input = Object.assign(document.createElement('input'), { type: 'file', accept, hidden: true });
  const done = (): void => input.remove();
  input.addEventListener('change', () => {
    const f = input.files?.[0];
    done();
    if (f) onFile(f);
  });
  input.addEventListener('cancel', done);
  document.body.append(input);
  input.click();
}
