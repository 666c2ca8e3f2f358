// Share links: the edited files (compressed) ride in the URL fragment next to the usual query
// (technique, parameters, time). Pure code; fflate does the deflate.
import { Inflate, deflateSync, strFromU8, strToU8 } from 'fflate';

export const SHARE_KEY = 'src';
/** Longest fragment we produce: links beyond this break in chat clients and some browsers. */
export const MAX_SHARE_CHARS = 32_000;
/** Most a link may unpack to: real edits are far smaller; a deflate bomb stops here, not in the page. */
export const MAX_SHARED_BYTES = 2_000_000;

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

/** Inflate in small steps so the output can be refused as soon as it passes `limit` bytes. */
function inflateAtMost(data: Uint8Array, limit: number): Uint8Array | undefined {
  const parts: Uint8Array[] = [];
  let size = 0;
  const inflate = new Inflate((chunk) => {
    size += chunk.length;
    if (size <= limit) parts.push(chunk);
  });
  if (data.length === 0) throw new Error('no data');
  const STEP = 1024; // at most ~1 MB of output per step (deflate expands 1032:1 at best)
  for (let o = 0; o < data.length && size <= limit; o += STEP) inflate.push(data.subarray(o, o + STEP), o + STEP >= data.length);
  if (size > limit) return undefined;
  const out = new Uint8Array(size);
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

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

/** Decode a location.hash; never throws. Messages name the layer that failed, the same in every engine. */
export function decodeShare(hash: string): Decoded {
  const h = hash.replace(/^#/, '');
  if (!h.startsWith(`${SHARE_KEY}=`)) return { ok: 'none' };
  const data = h.slice(SHARE_KEY.length + 1);
  if (data.length > MAX_SHARE_CHARS * 2) return { ok: false, message: 'The shared code in this link is too large to open.' };
  const damaged = (why: string): Decoded => ({ ok: false, message: `The shared code in this link is damaged or incomplete (${why}); its code is not applied.` });
  if (!/^[A-Za-z0-9_-]+$/.test(data)) return damaged('it is not base64url text');
  let raw: Uint8Array | undefined;
  try {
    raw = inflateAtMost(fromB64Url(data), MAX_SHARED_BYTES);
  } catch {
    return damaged('the compressed data is cut short or corrupt');
  }
  if (!raw) return { ok: false, message: `The shared code in this link unpacks to more than ${MAX_SHARED_BYTES / 1e6} MB; it was not opened.` };
  let json: unknown;
  try {
    json = JSON.parse(strFromU8(raw));
  } catch {
    return damaged('the unpacked text is not JSON');
  }
  if (typeof json !== 'object' || json === null || (json as SharePayload).v !== 1) return damaged('unknown format');
  const files = (json as SharePayload).files;
  if (typeof files !== 'object' || files === null) return damaged('no files');
  const techniques = (json as SharePayload).techniques;
  if (techniques !== undefined && !Array.isArray(techniques)) return damaged('the technique list is not a list');
  for (const [k, v] of Object.entries(files)) {
    if (typeof v !== 'string' || !/^[\w./-]+\.glsl$/.test(k) || k.split('/').includes('..')) return damaged(`bad file entry ${JSON.stringify(k.slice(0, 40))}`);
  }
  return { ok: true, payload: json as SharePayload };
}
