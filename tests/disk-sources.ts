// The shipped shader sources read from disk, keyed like src/shaders/sources.ts keys them.
import { readFileSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';

export function shippedFromDisk(root = 'shaders'): Map<string, string> {
  const out = new Map<string, string>();
  const walk = (dir: string): void => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.name.endsWith('.glsl')) out.set(relative(root, p).split('\\').join('/'), readFileSync(p, 'utf8'));
    }
  };
  walk(root);
  return out;
}
