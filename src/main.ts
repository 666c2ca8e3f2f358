// Wiring only: URL -> app state, app -> GUI, overlays, URL, window.lab.
import { App } from './app/app';
import { type Lab, createLab } from './app/lab-api';
import { syncUrl } from './app/url-sync';
import { parseUrl } from './app/url-state';
import { createContext, rendererName } from './gl/context';
import { startHud } from './gui/hud';
import { showLegend } from './gui/legend';
import { showErrors, showFatal, showWarnings } from './gui/messages';
import { createPanel } from './gui/panel';
import { DEFAULT_TECHNIQUE, TECHNIQUES } from './techniques';

declare global {
  interface Window {
    lab?: Lab;
  }
}

const byId = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;

function main(): void {
  const canvas = byId<HTMLCanvasElement>('view');
  const gl = createContext(canvas);
  if (!gl) {
    showFatal(
      byId('fatal'),
      'WebGL2 is not available',
      'This lab renders with WebGL2, which this browser or device does not provide (or has disabled). ' +
        'Try a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration is on.',
    );
    return;
  }

  const { state, warnings } = parseUrl(window.location.search, TECHNIQUES, DEFAULT_TECHNIQUE);
  const app = new App(gl, canvas);
  app.setTechnique(state.technique);
  Object.assign(app.params, state.params);
  app.gui = state.gui;
  if (state.time !== undefined) {
    app.clock.seek(state.time);
    app.clock.pause();
  }
  if (state.size) {
    app.size = state.size;
    canvas.classList.add('fixed-size');
    canvas.style.width = `${state.size.width}px`;
    canvas.style.height = `${state.size.height}px`;
  }
  for (const w of warnings) app.warn(w);

  const fileInput = document.createElement('input');
  fileInput.type = 'file';
  fileInput.accept = 'image/*';
  fileInput.hidden = true;
  document.body.append(fileInput);
  let fileChannel = 0;
  const loadFile = (channel: number, file: File): void => {
    app.channels
      .loadFile(channel, file, file.name)
      .then(() => app.changed())
      .catch((e: Error) => app.warn(e.message));
  };
  fileInput.addEventListener('change', () => {
    const f = fileInput.files?.[0];
    if (f) loadFile(fileChannel, f);
    fileInput.value = '';
  });
  canvas.addEventListener('dragover', (e) => e.preventDefault());
  canvas.addEventListener('drop', (e) => {
    e.preventDefault();
    const f = e.dataTransfer?.files[0];
    if (f) loadFile(0, f);
  });

  const panel = createPanel(app, (channel) => {
    fileChannel = channel;
    fileInput.click();
  });
  const urlChanged = syncUrl(app);
  const legend = byId('legend');
  const refreshLegend = (): void =>
    showLegend(legend, String(app.params.view ?? 'shaded'), app.channels.resolve(0, app.params.ch0 as string | undefined));
  const refreshMessages = (): void => {
    showErrors(byId('errors'), app.errors());
    showWarnings(byId('warnings'), app.warnings, () => {
      app.warnings = [];
      refreshMessages();
    });
  };
  app.events.technique = () => {
    panel.rebuild();
    refreshLegend();
  };
  app.events.messages = refreshMessages;
  app.events.state = () => {
    urlChanged();
    refreshLegend();
  };

  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLTextAreaElement) return;
    if (e.code === 'Space') {
      e.preventDefault();
      if (app.clock.paused) app.clock.resume();
      else app.clock.pause();
      app.changed();
    } else if (e.code === 'ArrowRight') {
      app.clock.step();
      app.changed();
    }
  });

  startHud(byId('hud'), app);
  byId('hud').hidden = !app.gui; // gui=0 is a clean view: no panel, no status line
  window.lab = createLab(app, rendererName(gl));
  refreshMessages();
  app.start();
  void app.ready.then(refreshLegend);
}

main();
