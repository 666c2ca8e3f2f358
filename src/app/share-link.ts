// Share links for the running app: the query carries technique, parameters and time; the fragment
// carries the edited files (compressed) and any imported technique they need.
import { type SharePayload, decodeShare, encodeShare } from '../share';
import type { App } from './app';
import { isUserTechniqueRecord } from './user-techniques';
import { serializeUrl } from './url-state';

export type LinkResult = { ok: true; url: string } | { ok: false; message: string };

export function shareLink(app: App): LinkResult {
  const ws = app.workspace;
  const files: Record<string, string> = {};
  for (const p of ws.edits.paths()) {
    const e = ws.edits.get(p);
    if (!e) continue;
    const needed = p.startsWith('user/') ? p.startsWith(`user/${app.tech.slug}/`) : ws.modified(p);
    if (needed) files[p] = e.text;
  }
  const rec = app.tech.user ? ws.record(app.tech.slug) : undefined;
  const payload: SharePayload = { v: 1, files, ...(rec ? { techniques: [rec] } : {}) };
  const query = serializeUrl({ technique: app.tech.slug, params: app.params, time: app.clock.time, gui: app.gui, size: app.size }, app.tech);
  const base = `${window.location.origin}${window.location.pathname}${query}`;
  if (Object.keys(files).length === 0) return { ok: true, url: base };
  const enc = encodeShare(payload);
  return enc.ok ? { ok: true, url: `${base}#${enc.fragment}` } : enc;
}

/**
 * Apply a share link's fragment before the first build. A local edit the link replaces is kept as a
 * backup in storage and named in a warning, so opening a link never loses work.
 */
export function applySharedFragment(app: App, hash: string): void {
  const d = decodeShare(hash);
  if (d.ok === 'none') return;
  if (d.ok === false) {
    // what runs instead: this browser's own edits where it has some, else the shipped shaders
    const own = app.workspace.edits.paths().filter((p) => !p.startsWith('user/'));
    app.warn(`${d.message} ${own.length > 0 ? `Showing this browser's own edits (${own.join(', ')}) over the shipped shaders.` : 'Showing the shipped shaders.'}`);
    return;
  }
  const ws = app.workspace;
  const records = d.payload.techniques ?? [];
  for (const r of records) if (isUserTechniqueRecord(r)) ws.adopt(r);
  const damaged = records.filter((r) => !isUserTechniqueRecord(r)).length;
  if (damaged > 0) app.warn(`this link carries ${damaged} damaged imported technique record${damaged > 1 ? 's' : ''}; left out`);
  for (const [path, text] of Object.entries(d.payload.files)) {
    const mine = ws.edits.get(path);
    if (mine && mine.text !== text) {
      try {
        window.localStorage.setItem(`texture-lab:backup:${path}`, mine.text);
      } catch {
        // no storage: the warning still says what happened
      }
      app.warn(`this link replaced your browser edit of ${path}; your version is kept in localStorage "texture-lab:backup:${path}"`);
    }
    if (path.startsWith('user/')) ws.edits.set(path, text, text);
    else ws.edit(path, text);
  }
  ws.setShipped(ws.shipped);
}
