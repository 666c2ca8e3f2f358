// The view a saved PNG carries: its share link in a tEXt chunk, and the checks a dropped file's
// link passes before the page opens it. Pure code. Only the link's query and fragment are used,
// always on this page's own address: a PNG can never send the page to another site or run script.
import { decodeShare, MAX_SHARE_CHARS } from '../share';
import { readPngTexts } from './png';

/** tEXt keyword of the view link. */
export const VIEW_KEY = 'texture-lab-view';
/** Longest link accepted: the share fragment's own limit plus room for the query. */
export const MAX_VIEW_LINK = MAX_SHARE_CHARS + 8192;

export type SavedView =
  | { ok: true; search: string; hash: string }
  | { ok: false; message: string }
  /** A PNG without our chunk, or no PNG at all (`png` false): an ordinary image. */
  | { ok: 'none'; png: boolean };

const refuse = (why: string): SavedView => ({ ok: false, message: `This PNG's saved view was not opened: ${why}.` });

/** Check a link as found in a PNG; never throws. */
export function viewFromLink(link: string): SavedView {
  if (link.length > MAX_VIEW_LINK) return refuse(`its link is ${link.length} characters long (at most ${MAX_VIEW_LINK})`);
  if (!/^[\x21-\x7e]+$/.test(link)) return refuse('its link has spaces or characters a URL cannot hold');
  let url: URL;
  try {
    url = new URL(link);
  } catch {
    return refuse('its link is not a URL');
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') return refuse(`its link is a ${url.protocol.replace(/:$/, '').slice(0, 20)} address, not a page of the lab`);
  if (!new URLSearchParams(url.search).has('technique')) return refuse('its link names no technique');
  if (url.hash !== '') {
    const d = decodeShare(url.hash);
    if (d.ok === 'none') return refuse('its link has a fragment the lab does not know');
    if (d.ok === false) return refuse(d.message.replace(/\.$/, '').toLowerCase());
  }
  return { ok: true, search: url.search, hash: url.hash };
}

/** The view saved in a PNG file's bytes. */
export function savedView(bytes: Uint8Array): SavedView {
  const r = readPngTexts(bytes);
  if (r.ok === 'not-png') return { ok: 'none', png: false };
  if (r.ok === false) {
    // a damaged PNG that is not ours goes on to the texture loader, which says it cannot decode it
    const t = new TextDecoder('latin1').decode(bytes.subarray(0, Math.min(bytes.length, 1 << 20)));
    return t.includes(`${VIEW_KEY}\0`) ? refuse(r.message) : { ok: 'none', png: true };
  }
  const link = r.texts.get(VIEW_KEY);
  return link === undefined ? { ok: 'none', png: true } : viewFromLink(link);
}
