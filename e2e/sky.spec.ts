// The sky samples no albedo (README "Techniques"): every technique skips its lookups where the ray
// misses the scene, whose colour takes none, except its implicit-derivative variants (gradients
// lookup=texture, the tiling methods' grads=implicit), whose texture() needs all four pixels of a
// 2x2 quad. No read-out shows a sky pixel's fetches (the sky's colour is the sky's in every view), so
// the test edits each technique file to write its own fetch count (view=fetches compiles the
// counter in) and whether the ray hit the sky as the pixel's colour.
import { readFileSync } from 'node:fs';
import { TECHNIQUES } from '../src/techniques';
import { expect, openLab, test } from './fixtures';

/** The line that gives a technique's pixel its colour; the read-out goes right after it. */
const COLOUR = /fragColor = sceneColor(?:Normal)?\([^;]*\);/;
const READOUT = 'fragColor = vec4(float(g_fetches) / 255.0, h.id == ID_SKY ? 1.0 : 0.0, 0.0, 1.0);';

interface Counts {
  sky: number;
  textured: number;
  skyMaxFetches: number;
  skyMinFetches: number;
  texturedMinFetches: number;
}

test('the sky reads no texel in any technique, but where texture() needs the whole quad', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openLab(page, 'technique=triplanar&t=2&view=fetches&size=160x90&gui=0');
  for (const t of TECHNIQUES) {
    const names = t.params.map((p) => p.name);
    const file = `techniques/${t.slug}.glsl`;
    const text = readFileSync(`shaders/${file}`, 'utf8');
    expect(text, `${file} sets its colour in one line`).toMatch(COLOUR);
    const code = text.replace(COLOUR, (line) => `${line} ${READOUT}`);
    // explicit lookups skip the sky; named, since shared parameters carry over between techniques
    const base = {
      view: 'fetches',
      ...(names.includes('lookup') ? { lookup: 'grad' } : {}),
      ...(names.includes('grads') ? { grads: 'continuous' } : {}),
      ...(names.includes('left') ? { left: 'same' } : {}),
    };
    const variants: { params: Record<string, unknown>; skySamples: boolean }[] = [{ params: base, skySamples: false }];
    if (names.includes('lookup')) variants.push({ params: { ...base, lookup: 'texture' }, skySamples: true });
    if (names.includes('grads')) variants.push({ params: { ...base, grads: 'implicit' }, skySamples: true });
    for (const v of variants) {
      const c = await page.evaluate(
        async ({ slug, file, code, params }) => {
          const lab = window.lab;
          if (!lab) throw new Error('no lab');
          await lab.set({ technique: slug, params });
          await lab.edit(file, code);
          await lab.set({ params });
          const errors = lab.errors();
          if (errors.length > 0) throw new Error(`${slug}: ${JSON.stringify(errors[0])}`);
          const { data } = lab.pixels();
          const out = { sky: 0, textured: 0, skyMaxFetches: 0, skyMinFetches: 255, texturedMinFetches: 255 };
          for (let i = 0; i < data.length; i += 4) {
            const fetches = data[i] ?? 0;
            if ((data[i + 1] ?? 0) > 127) {
              out.sky++;
              out.skyMaxFetches = Math.max(out.skyMaxFetches, fetches);
              out.skyMinFetches = Math.min(out.skyMinFetches, fetches);
            } else {
              out.textured++;
              out.texturedMinFetches = Math.min(out.texturedMinFetches, fetches);
            }
          }
          return out;
        },
        { slug: t.slug, file, code, params: v.params },
      );
      const what = `${t.slug} ${JSON.stringify(v.params)}`;
      console.log(`${what}: ${JSON.stringify(c satisfies Counts)}`);
      expect(c.sky, `${what}: sky pixels in the orbit view`).toBeGreaterThan(1000);
      expect(c.textured, `${what}: textured pixels`).toBeGreaterThan(5000);
      expect(c.texturedMinFetches, `${what}: every textured pixel reads its texture`).toBeGreaterThanOrEqual(1);
      if (v.skySamples) expect(c.skyMinFetches, `${what}: the implicit lookups run on the sky too`).toBeGreaterThanOrEqual(1);
      else expect(c.skyMaxFetches, `${what}: the sky reads no texel`).toBe(0);
    }
  }
  expect(consoleErrors).toEqual([]);
});
