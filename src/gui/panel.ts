// The lil-gui panel, built from the registry's parameter schema. The only module that imports
// lil-gui. Parameter controls write through app.setParams (the one validated path, see
// gui/param-binding.ts); programmatic changes show through .listen().
import GUI from 'lil-gui';
import type { App } from '../app/app';
import { CHANNELS } from '../app/channels';
import type { Param, ParamGroup } from '../params';
import { allTechniques } from '../techniques';
import { paramBinding } from './param-binding';

const FOLDERS: readonly [ParamGroup | undefined, string][] = [
  [undefined, 'Technique'],
  ['view', 'View'],
  ['camera', 'Camera'],
  ['texture', 'Texture'],
];

export interface Panel {
  gui: GUI;
  rebuild(): void;
  /** Keep a folder added by someone else (capture) after the technique's folders, which rebuild() adds anew. */
  keepLast(folder: GUI): void;
}

/** What the page does for the panel's buttons. */
export interface PanelActions {
  /** Open the file picker for a channel. */
  pickFile(channel: number): void;
  toggleEditor(): void;
  copyShareLink(): void;
  copyShadertoyCode(): void;
  downloadShadertoyJson(): void;
  openImport(): void;
  measure(): void;
  /** Set the sampler to what Shadertoy uses (no anisotropic filtering). */
  shadertoySampler?(): void;
}

/** `container`: the page's side column; the panel never covers the canvas. */
export function createPanel(app: App, actions: PanelActions, container: HTMLElement): Panel {
  const gui = new GUI({ title: 'Texture Lab', container, width: 270 });
  container.hidden = !app.gui;
  const pick = { technique: app.tech.slug };
  const options = (): Record<string, string> => Object.fromEntries(allTechniques().map((t) => [t.title, t.slug]));
  const onPick = (slug: string): void => void app.setTechnique(slug);
  let picker = gui.add(pick, 'technique', options()).name('technique').onChange(onPick).listen();

  const cmp = gui.addFolder('Compare & measure');
  const abView = {
    get compare(): string {
      return app.compositor.compare?.slug ?? 'none';
    },
    set compare(v: string) {
      app.setCompare(v);
    },
    get split(): number {
      return app.compositor.split;
    },
    set split(v: number) {
      app.setSplit(v);
    },
  };
  const compareOptions = (): Record<string, string> => ({ '— none —': 'none', ...options() });
  let comparePicker = cmp.add(abView, 'compare', compareOptions()).name('compare with (B)').listen();
  cmp.add(abView, 'split', 0, 1, 0.01).name('divider').listen();
  cmp.add(actions, 'measure').name('Measure');

  const share = gui.addFolder('Code, share, Shadertoy');
  share.add(actions, 'toggleEditor').name('show / hide code editor');
  share.add(actions, 'copyShareLink').name('copy share link');
  share.add(actions, 'copyShadertoyCode').name('Shadertoy: copy code');
  share.add(actions, 'downloadShadertoyJson').name('Shadertoy: download JSON');
  if (actions.shadertoySampler) share.add(actions, 'shadertoySampler').name('Shadertoy sampler state (aniso 1)');
  share.add(actions, 'openImport').name('import from Shadertoy…');

  const time = gui.addFolder('Time');
  const clock = app.clock;
  const timeView = {
    get time(): number {
      return clock.time;
    },
    set time(v: number) {
      clock.seek(v);
      app.changed();
    },
    playPause: (): void => {
      if (clock.paused) clock.resume();
      else clock.pause();
      app.changed();
    },
    restart: (): void => {
      clock.restart();
      app.changed();
    },
    step: (): void => {
      clock.step();
      app.changed();
    },
  };
  time.add(timeView, 'time', 0, 120, 0.01).name('iTime (s)').decimals(2).listen();
  time.add(timeView, 'playPause').name('pause / resume (space)');
  time.add(timeView, 'step').name('step 1/60 s (→)');
  time.add(timeView, 'restart').name('restart');

  let folders: GUI[] = [];
  let values = paramBinding([], () => app.params, () => undefined);
  const addParam = (folder: GUI, p: Param): void => {
    const c = p.kind === 'float' ? folder.add(values, p.name, p.min, p.max, p.step) : folder.add(values, p.name, [...p.options]);
    c.name(p.label).listen();
    if (p.help) c.domElement.title = p.help;
  };

  const rebuild = (): void => {
    // gui=0 (read from the URL once, at start) never shows the panel: no folders to build on every
    // switch (nor their listening controllers, which poll every animation frame)
    if (!app.gui) return;
    for (const f of folders) f.destroy();
    folders = [];
    picker = picker.options(options()).name('technique').onChange(onPick).listen(); // imports add entries
    comparePicker = comparePicker.options(compareOptions()).name('compare with (B)').listen();
    pick.technique = app.tech.slug;
    values = paramBinding(app.tech.params, () => app.params, (name, v) => app.setParams({ [name]: v }));
    for (const [group, title] of FOLDERS) {
      const ps = app.tech.params.filter((p) => p.group === group);
      if (ps.length === 0) continue;
      const f = gui.addFolder(group === undefined ? `${title}: ${app.tech.title}` : title);
      for (const p of ps) addParam(f, p);
      if (group === 'texture') {
        for (let i = 0; i < CHANNELS; i++) {
          if (!ps.some((p) => p.name === `ch${i}`)) continue;
          const mine = app.channels.userImage(i);
          f.add({ load: () => actions.pickFile(i) }, 'load').name(mine === undefined ? `iChannel${i}: load image…` : `iChannel${i}: ${mine} (load another…)`);
          if (mine !== undefined) {
            // the loaded image overrides the channel's texture: the way back to it (its event rebuilds the panel)
            f.add({ back: () => app.clearUserImage(i) }, 'back').name(`iChannel${i}: back to ${String(app.params[`ch${i}`])}`);
          }
        }
      }
      folders.push(f);
    }
    for (const f of last) f.domElement.parentElement?.append(f.domElement);
  };
  const last: GUI[] = [];
  rebuild();
  if (!app.gui) {
    gui.hide();
    // a listening controller polls its value every animation frame, shown or not
    for (const c of gui.controllersRecursive()) c.listen(false);
  }
  return { gui, rebuild, keepLast: (f) => void last.push(f) };
}
