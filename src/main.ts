// Wiring only: URL -> app state, app -> GUI, editor, overlays, URL, window.lab.
import { App } from './app/app';
import { CHANNELS } from './app/channels';
import { type Lab, createLab } from './app/lab-api';
import { applySharedFragment, shareLink } from './app/share-link';
import { exportCurrent, importInto } from './app/shadertoy-io';
import { applyUrl, syncUrl } from './app/url-sync';
import { bindClockKeys } from './app/keys';
import { preference, safeStorage } from './app/storage';
import { saveToDisk } from './app/save-to-disk';
import { createContext, rendererName } from './gl/context';
import { copyText, download, openImportDialog } from './gui/dialogs';
import type { Editor } from './gui/editor';
import { startHud } from './gui/hud';
import { watchInteraction } from './app/interaction';
import { startReferenceProgress } from './gui/reference-progress';
import { referenceMode, referenceProgress } from './app/reference';
import { showLegend } from './gui/legend';
import { showErrors, showFatal, showWarnings } from './gui/messages';
import { createPanel } from './gui/panel';
import { createSplitOverlay } from './gui/ab-split';
import { showMeasurement } from './gui/measure-panel';
import { measure } from './app/measure';
import { watchContextLoss } from './app/context-loss';
import { acceptFiles } from './gui/file-drop';
import { openImageFile, pickFile as pickOneFile, watchPageDrops } from './capture/png-drop';
import { addCaptureControls } from './gui/capture-controls';
import { startLayout } from './gui/layout';
import { isPhone } from './gui/layout-plan';
import { SHADERTOY_SAMPLER } from './shadertoy/export';
import { measureHost } from './app/hosts';

declare global {
  interface Window {
    lab?: Lab;
  }
}

const byId = <T extends HTMLElement>(id: string): T => document.getElementById(id) as T;
const EDITOR_KEY = 'texture-lab:editor-open';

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

  const storage = safeStorage();
  const app = new App(gl, canvas, storage); // loads the user's edits and imported techniques
  applySharedFragment(app, window.location.hash);
  const heldBack = app.safeMode.recover(); // code that hung the GPU last time does not run again
  applyUrl(app, window.location.search);
  const urlRefused = app.warnings.length > 0;
  // asked before the program's first draw: a query waits for the GPU process, busy with that draw afterwards
  const renderer = rendererName(gl);
  // the editor (CodeMirror, half the app's code) comes in its own chunk, only with the GUI on, and
  // loads while the program compiles
  const editorModule = app.gui ? import('./gui/editor') : undefined;
  // the page's layout first (editor shown or not, panel shown or not): the canvas has its final
  // size when prepare() sizes the drawing buffer, so the first frame need not resize it, which
  // would wait for the GPU process to finish building the program's pipeline
  const editorEl = byId('editor');
  let editor: Editor | undefined; // once its chunk is in
  const editorOpen = preference(storage, EDITOR_KEY);
  const setEditorOpen = (open: boolean): void => {
    editorEl.hidden = !open || !editorModule;
    editorOpen.set(open);
  };
  setEditorOpen(heldBack.length > 0 || (editorOpen.get() ?? window.innerWidth >= 1200));
  const panelEl = byId('panel');
  panelEl.hidden = !app.gui; // gui=0 is a clean view: no panel (createPanel keeps it so)
  const layout = startLayout(app, byId('stage'), editorEl, panelEl);
  app.prepare(); // the program compiles and the textures load while the controls are built

  const loadFile = (channel: number, file: File): void => {
    app.channels
      .loadFile(channel, file, file.name)
      .then(() => {
        app.changed();
        panel.rebuild(); // the channel's row names the loaded image and offers the way back
      })
      .catch((e: Error) => app.warn(e.message));
  };
  /** A loaded image cannot travel with a link or an export: say which texture they name instead. */
  const warnUserImages = (what: string): void => {
    for (let i = 0; i < CHANNELS; i++) {
      const name = app.channels.userImage(i);
      if (name !== undefined) app.warn(`${what} cannot carry your image ${name} on iChannel${i}: it names ${String(app.params[`ch${i}`])} there`);
    }
  };
  const importText = (text: string): Promise<string> =>
    importInto(app, text).catch((e: Error) => {
      // the message and its first compile error (the dialog shows them all)
      app.warn(`import failed: ${e.message.split('\n').slice(0, 2).join(' ')}`);
      throw e;
    });
  // a dropped PNG the lab saved reopens its view; any other image goes to iChannel0
  const dropImage = (f: File): void => void openImageFile(f, () => loadFile(0, f), (m) => app.warn(m));
  const pickFile = acceptFiles(canvas, { loadImage: loadFile, importText, dropImage });

  const panel = createPanel(app, {
    pickFile,
    toggleEditor: () => setEditorOpen(editorEl.hidden),
    copyShareLink: () => {
      const r = shareLink(app);
      warnUserImages('A share link');
      if (r.ok) void copyText('Share link', r.url);
      else app.warn(r.message);
    },
    shadertoySampler: () => app.setParams({ ...SHADERTOY_SAMPLER }),
    copyShadertoyCode: () => {
      warnUserImages('The Shadertoy export');
      void copyText('Shadertoy code', exportCurrent(app).code, 'paste it into a new shader’s Image tab');
    },
    downloadShadertoyJson: () => {
      warnUserImages('The Shadertoy export');
      download(`${app.tech.slug}.shadertoy.json`, exportCurrent(app).json);
    },
    openImport: () => openImportDialog(importText),
    measure: () => {
      const el = byId('measure');
      showMeasurement(el, 'measuring… (GPU timing, then the reference image strip by strip)');
      app.atFullResolution(() => measure(measureHost(app))).then(
        (m) => showMeasurement(el, m),
        (e: Error) => {
          showMeasurement(el, `Measure: ${e.message}`);
          // refused over a compile error: the message goes once the error is fixed (refreshMessages)
          if (app.errors().length > 0) el.dataset.untilCompiled = '1';
        },
      );
    },
  }, panelEl);
  const openSavedPng = (): void =>
    pickOneFile('image/png', (f) => void openImageFile(f, (png) => app.warn(png ? `${f.name}: no view saved in this PNG (load it as a texture with "load image…")` : `${f.name}: not a PNG file (a saved view is a PNG saved by this lab)`), (m) => app.warn(m)));
  addCaptureControls(panel, app, byId('capture'), openSavedPng);
  watchPageDrops(dropImage);
  if (isPhone(window.innerWidth, window.innerHeight)) panel.gui.close(); // the picture first; the panel opens on a tap
  const updateSplit = createSplitOverlay(byId('viewport'), canvas, app);
  const urlChanged = syncUrl(app);
  // the address bar says what runs, not the values that were refused (each named in a warning)
  if (urlRefused) urlChanged();
  const legend = byId('legend');
  const refreshLegend = (): void =>
    showLegend(legend, String(app.params.view ?? 'shaded'), app.channels.resolve(0, app.params.ch0 as string | undefined), Number(app.params.gain ?? 8), app.tech.weightsLegend, {
      compare: app.compositor.compare !== undefined,
      reference: referenceMode(app.params) !== undefined,
    });
  const refreshMessages = (): void => {
    const measureEl = byId('measure');
    if (measureEl.dataset.untilCompiled && app.errors().length === 0) {
      measureEl.hidden = true;
      delete measureEl.dataset.untilCompiled;
    }
    // an error's file:line opens that line in the code editor (opened if it was hidden)
    showErrors(byId('errors'), app.errors(), editorModule ? (e) => {
      setEditorOpen(true);
      editor?.reveal(e.file, e.line);
    } : undefined);
    showWarnings(byId('warnings'), app.warnings, () => app.clearWarnings());
    editor?.mark();
  };
  app.events.technique = () => {
    panel.rebuild();
    editor?.refresh();
    refreshLegend();
    urlChanged(); // the panel's technique picker and an import change the technique without a state event
    updateSplit(); // a technique may label halves of its own frame
  };
  app.events.sources = () => editor?.refresh();
  app.events.userImages = () => panel.rebuild();
  app.events.messages = refreshMessages;
  app.events.state = () => {
    urlChanged();
    refreshLegend();
    layout();
    updateSplit();
  };

  bindClockKeys(window, app.clock, () => app.changed());

  const lostEl = byId('lost');
  watchContextLoss(app, canvas, {
    lost: (m) => {
      lostEl.textContent = m;
      lostEl.hidden = false;
    },
    restored: () => {
      lostEl.hidden = true;
      refreshMessages();
      editor?.notice();
    },
  });
  void editorModule?.then(
    ({ createEditor }) => {
      editor = createEditor(editorEl, app, import.meta.env.DEV ? saveToDisk : undefined);
      if (heldBack[0]) editor.show(heldBack[0]);
      refreshMessages();
    },
    (e: Error) => app.warn(`the code editor did not load: ${e.message}`),
  );

  watchInteraction(window, (now) => app.budget.interact(now));
  startHud(byId('hud'), app);
  byId('hud').hidden = !app.gui; // gui=0 is a clean view: no panel, no status line
  if (app.gui) startReferenceProgress(byId('reference-progress'), referenceProgress);
  window.lab = createLab(app, renderer);
  refreshMessages();
  app.start();
  void app.ready.then(refreshLegend);
}

main();
