// The collaborators measure() and probes get from the running app: each a few functions and
// objects, built here so those modules never see the App itself (and can be tested with fakes).
import type { App } from './app';
import type { MeasureHost } from './measure';
import type { ProbeHost } from './probes';

export function measureHost(app: App): MeasureHost {
  return {
    gl: app.gl,
    // read when used: a context restore replaces both
    get programs() {
      return app.programs;
    },
    get drawer() {
      return app.drawer;
    },
    sources: () => app.sources(),
    scene: () => app.scene(),
    errors: () => app.errors(),
    drawCall: (overrides, run) => app.drawCall(overrides, run),
    renderOffscreen: (overrides, run) => app.renderOffscreen(overrides, run),
    invalidate: () => app.invalidate(),
  };
}

export function probeHost(app: App): ProbeHost {
  return {
    get programs() {
      return app.programs;
    },
    sources: () => app.sources(),
    params: () => app.params,
    paramList: () => app.tech.params,
    size: () => ({ width: app.canvas.width, height: app.canvas.height }),
    renderOffscreen: (overrides, run) => app.renderOffscreen(overrides, run),
  };
}
