import { button } from './dom';
import { toast } from './toast';
// Small modal dialogs: show text to copy (when the clipboard is not available), and the Shadertoy
// import dialog (paste code or JSON, or pick a file). All text is set as text, never as HTML.
function dialog(title: string): { d: HTMLDialogElement; body: HTMLDivElement; close: () => void } {
  const d = document.createElement('dialog');
  d.className = 'lab-dialog';
  const h = document.createElement('h2');
  h.textContent = title;
  const body = document.createElement('div');
  d.append(h, body);
  document.body.append(d);
  const close = (): void => {
    d.close();
    d.remove();
  };
  d.addEventListener('cancel', close);
  d.showModal();
  return { d, body, close };
}


/**
 * Copy to the clipboard and say so, or show the text selected in a dialog where that is refused.
 * `title` names what is copied ("Share link"); `hint`, if any, says what to do with it.
 */
export async function copyText(title: string, text: string, hint = ''): Promise<'copied' | 'shown'> {
  try {
    await navigator.clipboard.writeText(text);
    toast(`${title} copied to the clipboard${hint ? ` — ${hint}` : ''}`);
    return 'copied';
  } catch {
    const { body, close } = dialog(hint ? `${title} (${hint})` : title);
    const ta = document.createElement('textarea');
    ta.value = text;
    ta.readOnly = true;
    body.append(ta, button('close', '', close));
    ta.select();
    return 'shown';
  }
}

export function download(name: string, text: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** The import dialog; `onImport` resolves when imported or rejects with the message to show. */
export function openImportDialog(onImport: (text: string) => Promise<unknown>): void {
  const { d, body, close } = dialog('Import from Shadertoy');
  d.classList.add('import');
  const hint = document.createElement('p');
  hint.textContent = 'Paste the Image tab code (Common part first, if any), or a Shadertoy JSON export (API or save format), or pick a .json / .glsl file.';
  const ta = document.createElement('textarea');
  ta.placeholder = 'void mainImage( out vec4 fragColor, in vec2 fragCoord ) { ... }';
  const file = document.createElement('input');
  file.type = 'file';
  file.accept = '.json,.glsl,.frag,.txt,application/json,text/plain';
  const msg = document.createElement('pre');
  msg.className = 'message';
  const run = (text: string): void => {
    msg.textContent = 'importing…';
    onImport(text).then(close, (e: Error) => {
      msg.textContent = e.message;
    });
  };
  file.addEventListener('change', () => {
    const f = file.files?.[0];
    if (f) f.text().then(run, () => (msg.textContent = `could not read ${f.name}`));
  });
  body.append(hint, ta, file, msg, button('import', '', () => run(ta.value)), button('cancel', '', close));
  ta.focus();
}
