// The technique registry: one entry per technique drives the GUI, the URL state, the exports and
// the test suites. Adding a technique is one shader file under shaders/techniques/ plus one entry
// in the family's file under registry/.
import type { Technique } from './registry/common';
import { MAPPING } from './registry/mapping';

export type { Technique } from './registry/common';

export const TECHNIQUES: readonly Technique[] = [...MAPPING];

export function findTechnique(slug: string): Technique | undefined {
  return TECHNIQUES.find((t) => t.slug === slug);
}

export const DEFAULT_TECHNIQUE = 'triplanar';
