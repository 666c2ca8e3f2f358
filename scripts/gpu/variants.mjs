// Which options the GPU harness times beside every technique at its defaults (pure, unit-tested).

/** The options whose GPU cost the report compares, as extra harness entries named slug+param=value. */
export function variants(slugs) {
  const out = [];
  const add = (slug, params) => {
    if (slugs.includes(slug)) out.push({ name: `${slug}+${Object.entries(params).map(([k, v]) => `${k}=${v}`).join('+')}`, slug, params });
  };
  for (const n of ['naive', 'udn', 'whiteout', 'rnm']) for (const s of ['triplanar', 'biplanar']) add(s, { normals: n });
  for (const s of ['tiling-offset', 'tiling-voronoi', 'tiling-virtual', 'tiling-hex']) add(s, { blend: 'variance' });
  for (const d of ['hardware', 'quad', 'analytic', 'cone']) add('ray-differentials', { left: 'same', derivatives: d });
  return out;
}

/** The repetition breakers, each timed at its defaults (the plain repeat is their baseline). */
export const REPETITION_METHODS = ['tiling-offset', 'tiling-voronoi', 'tiling-virtual', 'tiling-hex', 'tiling-histogram'];

/**
 * The harness entry of a method as the report's repetition table labels it ("tiling-hex
 * blend=variance" -> "tiling-hex+blend=variance"; the default blend, linear, is the bare slug).
 */
export function harnessName(label) {
  return label.replace(/ blend=linear$/, '').replace(/ blend=/, '+blend=');
}
