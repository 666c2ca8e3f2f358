// The Content-Security-Policy of the built app: scripts only from our own origin (no inline script,
// no eval), and everything else as narrow as the app allows. Inline styles stay allowed: lil-gui and
// CodeMirror inject <style> elements at run time (their text varies with what is mounted, so no
// hash can name it), and a style cannot run script. Delivered as a <meta> in the built index.html
// (works on any static host) and, by `vite preview`, also as a header (which adds frame-ancestors,
// a directive a <meta> may not carry). Dev mode is left alone: Vite's HMR client needs inline code.
// Node-only code, loaded by vite.config.ts.
import type { Plugin } from 'vite';

const DIRECTIVES: readonly [string, string][] = [
  ['default-src', "'self'"],
  ['script-src', "'self'"],
  ['style-src', "'self' 'unsafe-inline'"],
  ['img-src', "'self' data: blob:"], // the data: favicon; user images are decoded from blobs
  ['connect-src', "'self'"], // fetch of the shipped textures
  ['font-src', "'self' data:"], // lil-gui's icon font is a data: URL in its injected CSS
  ['object-src', "'none'"],
  ['base-uri', "'none'"],
  ['form-action', "'none'"],
];

export const CSP_META = DIRECTIVES.map(([k, v]) => `${k} ${v}`).join('; ');
export const CSP_HEADER = `${CSP_META}; frame-ancestors 'none'`;

/** Put the policy into the built index.html, first thing after the charset, before any script. */
export function cspMeta(): Plugin {
  return {
    name: 'texture-lab-csp',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html) {
        const meta = `<meta http-equiv="Content-Security-Policy" content="${CSP_META}" />`;
        const out = html.replace(/(<meta charset="[^"]*"\s*\/?>)/i, `$1\n    ${meta}`);
        if (out === html) throw new Error('csp: index.html has no <meta charset> to put the policy after');
        return out;
      },
    },
  };
}
