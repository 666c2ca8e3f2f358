// The technique registry: one entry per technique drives the GUI, the URL state, the exports and
// the test suites. Adding a technique is one shader file under shaders/techniques/ plus one entry
// in the family's file under registry/.
import type { Technique } from './registry/common';
import { MAPPING } from './registry/mapping';
import { TILING } from './registry/tiling';

export type { Technique } from './registry/common';

export const TECHNIQUES: readonly Technique[] = [...MAPPING, ...TILING];

/** Techniques the user imported this session or earlier (kept in the browser). */
const userTechniques: Technique[] = [];

/** The shipped registry followed by the user's imported techniques. */
export function allTechniques(): readonly Technique[] {
  return [...TECHNIQUES, ...userTechniques];
}

export function addUserTechnique(t: Technique): void {
  removeUserTechnique(t.slug);
  userTechniques.push(t);
}

export function removeUserTechnique(slug: string): void {
  const i = userTechniques.findIndex((t) => t.slug === slug);
  if (i >= 0) userTechniques.splice(i, 1);
}

export function findTechnique(slug: string): Technique | undefined {
  return allTechniques().find((t) => t.slug === slug);
}

export const DEFAULT_TECHNIQUE = 'triplanar';
