// Path helpers shared by the dev-server plugins (Node only).
import { isAbsolute, relative } from 'node:path';

/** True when `p` lies strictly inside the folder `root`. */
export function inside(root: string, p: string): boolean {
  const r = relative(root, p);
  return r !== '' && !r.startsWith('..') && !isAbsolute(r);
}
