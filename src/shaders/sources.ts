// The shipped shader sources, as raw strings keyed by their path under shaders/
// (e.g. "techniques/triplanar.glsl"), all in one module (dev-server/shader-sources.ts). With the dev
// server, a saved file arrives as its new text (dev-server/shader-push.ts) and a new or deleted one
// through Vite's HMR re-running this module; either way the new map is announced as a "lab:shaders"
// window event.
import files from 'virtual:shader-sources';
import { SHADER_PUSH_EVENT, type ShaderPush } from '../dev-server/routes';

export const shippedSources: ReadonlyMap<string, string> = new Map(Object.entries(files));

export const SHADERS_EVENT = 'lab:shaders';

/** When the last pushed save reached the dev server and the page (Date.now() clocks), for the benchmark. */
export const lastPush = { changedAt: NaN, receivedAt: NaN };

if (import.meta.hot) {
  let current: ReadonlyMap<string, string> = shippedSources;
  const announce = (next: ReadonlyMap<string, string>): void => {
    current = next;
    window.dispatchEvent(new CustomEvent(SHADERS_EVENT, { detail: next }));
  };
  import.meta.hot.on(SHADER_PUSH_EVENT, (push: ShaderPush) => {
    lastPush.changedAt = push.changedAt;
    lastPush.receivedAt = Date.now();
    if (current.get(push.path) === push.content) return;
    announce(new Map([...current, [push.path, push.content]]));
  });
  import.meta.hot.accept((mod) => {
    const next = (mod as { shippedSources?: ReadonlyMap<string, string> } | undefined)?.shippedSources;
    if (next) announce(next);
  });
}
