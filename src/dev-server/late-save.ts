// Dev-server guard against lost saves. The file watcher (chokidar, inside Vite) reports a file's
// "change" at most once per 50 ms and DROPS the changes that follow inside that window: an editor
// that writes twice in quick succession (format on save, a save right after an undo) would leave
// the page on the first version. After every reported change under shaders/ (and src/) this looks at the file
// again once the window has passed and, if its content moved on, reports the change once more.
// The same guard watches src/, whose saves rebuild the app bundle (app-bundle.ts).
// Node-only code, loaded by vite.config.ts.
import { readFileSync } from 'node:fs';
import type { Plugin } from 'vite';
import { inside } from './paths.ts';

/** chokidar's change throttle is 50 ms; look again a little after it. */
export const RECHECK_MS = 120;

/** The part of a watcher this needs (Vite's `server.watcher` is a chokidar FSWatcher). */
export interface ChangeSource {
  on(event: 'change', listener: (file: string) => void): unknown;
  emit(event: 'change', file: string): boolean;
}

function contentOf(file: string): string | undefined {
  try {
    return readFileSync(file, 'utf8');
  } catch {
    return undefined; // removed meanwhile: the watcher reports that itself
  }
}

/**
 * Watch `watcher` for changes under `root` and re-report a change whose content moved on within
 * `delayMs`. Returns a function that cancels pending re-checks (server close, tests).
 */
export function recheckLateSaves(watcher: ChangeSource, root: string, delayMs = RECHECK_MS): () => void {
  const timers = new Map<string, ReturnType<typeof setTimeout>>();
  watcher.on('change', (file) => {
    if (!inside(root, file)) return;
    const seen = contentOf(file);
    clearTimeout(timers.get(file));
    timers.set(
      file,
      setTimeout(() => {
        timers.delete(file);
        const now = contentOf(file);
        // the re-report goes through this listener again, so a burst of saves ends on the last one
        if (now !== undefined && now !== seen) watcher.emit('change', file);
      }, delayMs),
    );
  });
  return () => {
    for (const t of timers.values()) clearTimeout(t);
    timers.clear();
  };
}

/** The guard over each of `roots` (shaders/ for the shader push, src/ for the app bundle's rebuild). */
export function lateSaveGuard(...roots: string[]): Plugin {
  return {
    name: 'texture-lab-late-save',
    apply: 'serve',
    configureServer(server) {
      const cancels = roots.map((r) => recheckLateSaves(server.watcher, r));
      server.httpServer?.once('close', () => cancels.forEach((c) => c()));
    },
  };
}
