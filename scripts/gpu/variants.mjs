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
