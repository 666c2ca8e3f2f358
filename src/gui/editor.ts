// The code editor panel (CodeMirror 6): the current technique's file and the library files it
// includes as tabs; edits compile as you type (debounced) or on Ctrl/Cmd+Enter; compile errors are
// marked at their line in the file they belong to; modified files are marked and revertible.
import { StreamLanguage } from '@codemirror/language';
import { type Diagnostic, lintGutter, setDiagnostics } from '@codemirror/lint';
import { EditorState, Prec } from '@codemirror/state';
import { EditorView, keymap } from '@codemirror/view';
import { oneDark } from '@codemirror/theme-one-dark';
import { basicSetup } from 'codemirror';
import type { App } from '../app/app';
import { resolveIncludes } from '../shaders/includes';
import { button } from './dom';
import { glslEs3 } from './glsl-es3';

const DEBOUNCE_MS = 350;
/** A file's #include lines: what decides which files the technique's tabs list. */
const includeLines = (text: string): string => text.split('\n').filter((l) => /^\s*#\s*include\b/.test(l)).join('\n');

export interface Editor {
  /** The technique or the sources changed: refresh tabs, text and markers. */
  refresh(): void;
  /** Errors changed: re-mark them. */
  mark(): void;
  show(path: string): void;
  /** Show a file at a line, the cursor there and the editor focused (an error clicked in the list). */
  reveal(path: string, line: number): void;
  /** Re-render the notices (stale files, safe mode). */
  notice(): void;
}

export function createEditor(root: HTMLElement, app: App, saveToDisk: ((path: string, text: string) => Promise<void>) | undefined): Editor {
  const tabs = document.createElement('nav');
  tabs.className = 'tabs';
  const notice = document.createElement('div');
  notice.className = 'notice';
  notice.hidden = true;
  const bar = document.createElement('div');
  bar.className = 'bar';
  const host = document.createElement('div');
  host.className = 'cm-host';
  root.append(tabs, bar, notice, host);

  let path = app.tech.file;
  let timer: number | undefined;
  const states = new Map<string, EditorState>();

  const compileNow = (): boolean => {
    window.clearTimeout(timer);
    timer = undefined;
    if (app.workspace.suspendedPaths().length > 0) app.workspace.unsuspend(); // an explicit retry
    app.rebuild();
    renderNotice();
    return true;
  };

  const extensions = [
    basicSetup,
    oneDark,
    StreamLanguage.define(glslEs3),
    lintGutter(),
    // highest precedence: basicSetup binds Mod-Enter to "insert blank line"
    Prec.highest(keymap.of([{ key: 'Mod-Enter', run: compileNow, preventDefault: true }])),
    EditorView.updateListener.of((u) => {
      states.set(path, u.state); // cursor, selection and undo history survive a tab switch or reload
      if (!u.docChanged) return;
      const text = u.state.doc.toString();
      app.workspace.edit(path, text); // persisted at once: nothing is lost
      // the tab list changes only with the #include lines: resolve the includes again only then
      renderTabs(includeLines(text) !== includeLines(u.startState.doc.toString()));
      window.clearTimeout(timer);
      timer = window.setTimeout(compileNow, DEBOUNCE_MS);
    }),
  ];

  const stateFor = (p: string): EditorState => {
    const text = app.workspace.textFor(p) ?? '';
    const s = states.get(p);
    if (s && s.doc.toString() === text) return s;
    const fresh = EditorState.create({ doc: text, extensions });
    states.set(p, fresh);
    return fresh;
  };
  const view = new EditorView({ state: stateFor(path), parent: host });

  /**
   * The technique's files as tabs: the technique (and its Common part) first, then the files it
   * includes itself, then theirs, and so on; `deep` marks what only other library files include.
   */
  const files = (): { path: string; deep: boolean }[] => {
    const t = app.tech;
    const r = resolveIncludes(t.file, (p) => app.workspace.sources().get(p), 1, t.common ? [t.common] : []);
    if (r.files.length === 0) return [{ path: t.file, deep: false }];
    return r.files
      .map((f, i) => ({ path: f, depth: r.depths[i] ?? 0 }))
      .sort((a, b) => a.depth - b.depth) // stable: include order within a depth
      .map((f) => ({ path: f.path, deep: f.depth > 1 }));
  };

  // a tab shows the file name, with its folder where two files share a name
  const label = (f: string, all: readonly string[]): string => {
    const name = f.split('/').pop() ?? f;
    return all.filter((g) => g.endsWith(`/${name}`) || g === name).length > 1 ? f.split('/').slice(-2).join('/') : name;
  };

  let listed: { path: string; deep: boolean }[] = [];
  /** Redraw the tabs and buttons; `resolve`: the file list may have changed, walk the includes again. */
  const renderTabs = (resolve: boolean): void => {
    if (resolve || listed.length === 0) listed = files();
    const all = listed.map((f) => f.path);
    tabs.replaceChildren(
      ...listed.map(({ path: f, deep }) => {
        const b = button(`${label(f, all)}${app.workspace.modified(f) ? ' ●' : ''}`, deep ? `${f} (included by another library file)` : f, () => show(f));
        const broken = app.errors().some((e) => e.file === f);
        b.className = `tab${f === path ? ' active' : ''}${deep ? ' deep' : ''}${broken ? ' broken' : ''}`;
        if (broken) b.title = `${b.title} — has a compile error`;
        b.dataset.path = f;
        return b;
      }),
    );
    revert.disabled = !app.workspace.modified(path);
    if (save) save.disabled = !app.workspace.modified(path) || path.startsWith('user/');
  };

  const revert = button('revert to file', 'discard your browser edits of this file', () => {
    app.workspace.revert(path);
    states.delete(path);
    view.setState(stateFor(path));
    renderTabs(true);
    compileNow();
  });
  const save = saveToDisk
    ? button('save to disk', 'write this file back under shaders/ (dev server only)', () => {
        saveToDisk(path, view.state.doc.toString()).catch((e: Error) => app.warn(e.message));
      })
    : undefined;
  const title = document.createElement('span');
  title.className = 'path';
  bar.append(title, button('▶ compile', 'compile now (Ctrl/Cmd+Enter)', compileNow), revert, ...(save ? [save] : []));

  const renderNotice = (): void => {
    const stale = app.workspace.stale();
    const held = app.workspace.suspendedPaths();
    notice.replaceChildren();
    notice.hidden = stale.length === 0 && held.length === 0;
    if (held.length > 0) {
      const row = document.createElement('div');
      row.className = 'safe-mode';
      row.append(
        document.createTextNode(
          `Safe mode: your code in ${held.join(', ')} hung the GPU (the context was lost while it ran), so it is not running: the shipped version is. It is still here to fix. `,
        ),
        button('try it again', 'run your edited code again', compileNow),
      );
      notice.append(row);
    }
    for (const f of stale) {
      const row = document.createElement('div');
      row.append(
        document.createTextNode(`${f} changed on disk while you have browser edits of it. `),
        button('load disk version', 'discard your edit and show the file from disk', () => {
          app.workspace.revert(f);
          states.delete(f);
          refresh();
          compileNow();
        }),
        button('keep mine', 'keep your browser edit', () => {
          app.workspace.keepMine(f);
          renderNotice();
        }),
      );
      notice.append(row);
    }
  };

  const show = (p: string): void => {
    path = p;
    title.textContent = p;
    view.setState(stateFor(p));
    mark(); // also redraws the tabs
  };

  const mark = (): void => {
    const doc = view.state.doc;
    const diags: Diagnostic[] = app
      .errors()
      .filter((e) => e.file === path)
      .map((e) => {
        const line = doc.line(Math.min(Math.max(e.line, 1), doc.lines));
        return { from: line.from, to: line.to, severity: 'error', message: e.message };
      });
    view.dispatch(setDiagnostics(view.state, diags));
    renderTabs(false); // a tab whose file has an error says so
  };

  const reveal = (p: string, lineNo: number): void => {
    if (p !== path) show(p);
    const doc = view.state.doc;
    const line = doc.line(Math.min(Math.max(lineNo, 1), doc.lines));
    view.dispatch({ selection: { anchor: line.from }, effects: EditorView.scrollIntoView(line.from, { y: 'center' }) });
    view.focus();
  };

  const refresh = (): void => {
    listed = files();
    if (!listed.some((f) => f.path === path)) path = app.tech.file;
    show(path);
    renderNotice();
  };

  refresh();
  return { refresh, mark, show, reveal, notice: renderNotice };
}
