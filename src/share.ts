// Share links: the edited files (compressed) ride in the URL fragment next to the usual query
// (technique, parameters, time). Pure code; fflate does the deflate.
import { deflateSync, inflateSync, strFromU8, strToU8 } from 'fflate';

export const SHARE_KEY = 'src';
/** Longest fragment we produce: links beyond this break in chat clients and some browsers. */
export const MAX_SHARE_CHARS = 32_000;

export interface SharePayload {
  v: 1;
  /** Edited files by path under shaders/. */
  files: Record<string, string>;
  /** User techniques the link needs (imported shaders). */
  techniques?: unknown[];
}

const toB64Url = (u8: Uint8Array): string => {
  let s = '';
  for (const b of u8) s += String.fromCharCode(b);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};
const fromB64Url = (s: string): Uint8Array => {
  const b = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
  const u8 = new Uint8Array(b.length);
  for (let i = 0; i < b.length; i++) u8[i] = b.charCodeAt(i);
  return u8;
};

export type Encoded = { ok: true; fragment: string } | { ok: false; message: string };

export function encodeShare(p: SharePayload): Encoded {
  const data = toB64Url(deflateSync(strToU8(JSON.stringify(p)), { level: 9 }));
  const fragment = `${SHARE_KEY}=${data}`;
  if (fragment.length > MAX_SHARE_CHARS) {
    return { ok: false, message: `The edits are too large to share as a link (${Math.round(fragment.length / 1000)} k characters compressed; the limit is ${MAX_SHARE_CHARS / 1000} k). Revert some files or use "download JSON".` };
  }
  return { ok: true, fragment };
}

export type Decoded = { ok: true; payload: SharePayload } | { ok: false; message: string } | { ok: 'none' };

/** Decode a location.hash; never throws. */
export function decodeShare(hash: string): Decoded {
  const h = hash.replace(/^#/, '');
  if (!h.startsWith(`${SHARE_KEY}=`)) return { ok: 'none' };
  const data = h.slice(SHARE_KEY.length + 1);
  if (data.length > MAX_SHARE_CHARS * 2) return { ok: false, message: 'The shared code in this link is too large to open.' };
  try {
    const json = JSON.parse(strFromU8(inflateSync(fromB64Url(data)))) as unknown;
    if (typeof json !== 'object' || json === null || (json as SharePayload).v !== 1) throw new Error('unknown format');
    const files = (json as SharePayload).files;
    if (typeof files !== 'object' || files === null) throw new Error('no files');
    for (const [k, v] of Object.entries(files)) {
      if (typeof v !== 'string' || !/^[\w./-]+\.glsl$/.test(k) || k.split('/').includes('..')) throw new Error(`bad file entry ${k.slice(0, 40)}`);
    }
    return { ok: true, payload: json as SharePayload };
  } catch (e) {
    return { ok: false, message: `The shared code in this link is damaged or incomplete (${(e as Error).message.slice(0, 80)}); showing the shipped shaders instead.` };
  }
}
