// Keeps the address bar in step with the state (replaceState, throttled), so any view can be shared.
import { findTechnique } from '../techniques';
import type { App } from './app';
import { serializeUrl } from './url-state';

export function syncUrl(app: App): () => void {
  let timer: number | undefined;
  const write = (): void => {
    timer = undefined;
    const search = serializeUrl(
      {
        technique: app.tech.slug,
        params: app.params,
        time: app.clock.paused ? app.clock.time : undefined,
        gui: app.gui,
        size: app.size,
        compare: app.compositor.compare?.slug,
        split: app.compositor.split,
      },
      findTechnique(app.tech.slug),
    );
    if (search !== window.location.search) history.replaceState(null, '', `${window.location.pathname}${search}`);
  };
  return () => {
    if (timer === undefined) timer = window.setTimeout(write, 150);
  };
}
