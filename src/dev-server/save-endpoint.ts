// Dev-server endpoint behind "save to disk": POST /__lab/save {path, content} writes one file
// under shaders/ (which then hot-reloads). It accepts only plain relative .glsl paths that resolve
// inside shaders/ (no "..", no absolute or encoded paths, no symlinks out of the tree) and only
// same-origin requests. Node-only code, loaded by vite.config.ts; never part of the page bundle.
import { lstatSync, realpathSync, writeFileSync } from 'node:fs';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { dirname, join, resolve } from 'node:path';
import type { Plugin } from 'vite';
import { inside } from './paths.ts';
import { SAVE_ROUTE } from './routes.ts';

const MAX_BYTES = 512 * 1024;
const SAFE = /^[A-Za-z0-9_-]+(\/[A-Za-z0-9_.-]+)*\.glsl$/;

export type PathCheck = { ok: true; file: string } | { ok: false; reason: string };

/** Where `requested` (relative to shaders/) may be written, or why not. */
export function checkShaderPath(shadersRoot: string, requested: unknown): PathCheck {
  if (typeof requested !== 'string' || requested.length === 0 || requested.length > 200) return { ok: false, reason: 'path must be a non-empty string' };
  if (!SAFE.test(requested) || requested.split('/').some((s) => s === '.' || s === '..')) {
    return { ok: false, reason: 'path must be a plain relative .glsl path inside shaders/ (letters, digits, - _ . /)' };
  }
  const root = realpathSync(shadersRoot);
  const file = resolve(root, requested);
  if (!inside(root, file)) return { ok: false, reason: 'path leaves shaders/' };
  let dir: string;
  try {
    dir = realpathSync(dirname(file)); // the folder must exist, and really be inside shaders/
  } catch {
    return { ok: false, reason: 'folder does not exist under shaders/' };
  }
  if (dir !== root && !inside(root, dir)) return { ok: false, reason: 'folder is a link out of shaders/' };
  try {
    if (lstatSync(file).isSymbolicLink()) return { ok: false, reason: 'file is a symbolic link' };
  } catch {
    // a new file: fine
  }
  return { ok: true, file: join(dir, requested.split('/').pop() ?? '') };
}

function send(res: ServerResponse, status: number, body: unknown): void {
  res.statusCode = status;
  res.setHeader('Content-Type', 'application/json');
  res.end(JSON.stringify(body));
}

function sameOrigin(req: IncomingMessage): boolean {
  const origin = req.headers.origin;
  if (!origin) return req.headers['sec-fetch-site'] === undefined || req.headers['sec-fetch-site'] === 'same-origin';
  try {
    return new URL(origin).host === req.headers.host;
  } catch {
    return false;
  }
}

export function saveEndpoint(shadersRoot: string): Plugin {
  return {
    name: 'texture-lab-save',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use(SAVE_ROUTE, (req, res) => {
        if (req.method !== 'POST') return send(res, 405, { error: 'POST only' });
        if (!sameOrigin(req)) return send(res, 403, { error: 'cross-origin request refused' });
        let size = 0;
        const chunks: Buffer[] = [];
        req.on('data', (c: Buffer) => {
          size += c.length;
          if (size <= MAX_BYTES) chunks.push(c);
        });
        req.on('end', () => {
          if (size > MAX_BYTES) return send(res, 413, { error: `file too large (limit ${MAX_BYTES / 1024} KB)` });
          let body: { path?: unknown; content?: unknown };
          try {
            body = JSON.parse(Buffer.concat(chunks).toString('utf8')) as typeof body;
          } catch {
            return send(res, 400, { error: 'body must be JSON {path, content}' });
          }
          if (typeof body.content !== 'string') return send(res, 400, { error: 'content must be a string' });
          const check = checkShaderPath(shadersRoot, body.path);
          if (!check.ok) return send(res, 403, { error: `refused: ${check.reason}` });
          try {
            writeFileSync(check.file, body.content);
          } catch (e) {
            return send(res, 500, { error: `write failed: ${(e as Error).message}` });
          }
          send(res, 200, { ok: true, path: body.path });
        });
      });
    },
  };
}

