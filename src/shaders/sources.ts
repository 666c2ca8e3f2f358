// The shipped shader sources, as raw strings keyed by their path under shaders/
// (e.g. "techniques/triplanar.glsl"). With the dev server, Vite's HMR re-runs this module on every
// save under shaders/ and the new map is announced as a "lab:shaders" window event.
const raw = import.meta.glob('/shaders/**/*.glsl', { query: '?raw', import: 'default', eager: true });

function byPath(mods: Record<string, unknown>): Map<string, string> {
  const out = new Map<string, string>();
  for (const [k, v] of Object.entries(mods)) out.set(k.replace(/^\/shaders\//, ''), String(v));
  return out;
}

export const shippedSources: ReadonlyMap<string, string> = byPath(raw);

export const SHADERS_EVENT = 'lab:shaders';

if (import.meta.hot) {
  import.meta.hot.accept((mod) => {
    const next = (mod as { shippedSources?: ReadonlyMap<string, string> } | undefined)?.shippedSources;
    if (next) window.dispatchEvent(new CustomEvent(SHADERS_EVENT, { detail: next }));
  });
}
