// Capture: lab.screenshot at any size (tiled above one draw, without a seam; at the canvas's size
// the canvas's own pixels), the view link inside the PNG (drop it on a fresh page and the view comes
// back; a hostile link is refused), and offline recording (WebM that ffprobe counts frame by frame,
// a zip of PNGs whose frame i is the lab at t0 + i/fps, cancel that leaves nothing behind).
import type { Page } from '@playwright/test';
import { unzipSync } from 'fflate';
import { PNG } from 'pngjs';
import { encodePng } from '../src/capture/png';
import { VIEW_KEY } from '../src/capture/view-link';
import { expect, expectRendered, openLab, test, waitForLab } from './fixtures';
import { probeWebm } from './video-probe';

declare global {
  interface Window {
    /** Test helper installed by the specs: a Blob as base64. */
    b64?: (b: Blob) => Promise<string>;
  }
}

const installB64 = (page: Page) =>
  page.evaluate(() => {
    window.b64 = (b: Blob) =>
      new Promise((resolve) => {
        const r = new FileReader();
        r.onload = () => resolve(String(r.result).split(',')[1] ?? '');
        r.readAsDataURL(b);
      });
  });

test('lab.screenshot: at the canvas size (its default) the canvas pixel for pixel; 1920x1080 the same in tiles as in one draw', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  await openLab(page, 'technique=triplanar&t=2&size=320x180&gui=0');
  await installB64(page);
  const small = await page.evaluate(async () => {
    const lab = window.lab;
    if (!lab) throw new Error('no lab');
    const shot = await lab.screenshot(); // no size: the canvas's
    return window.b64?.(shot);
  });
  const png = PNG.sync.read(Buffer.from(small ?? '', 'base64'));
  expect([png.width, png.height]).toEqual([320, 180]);
  const canvas = await page.evaluate(() => window.lab?.pixels().data ?? new Uint8Array(0)); // typed: see captureCanvas
  let differ = 0;
  for (let y = 0; y < 180; y++) {
    for (let x = 0; x < 320 * 4; x++) if (png.data[y * 1280 + x] !== canvas[(179 - y) * 1280 + x]) differ++;
  }
  expect(differ, 'bytes that differ from the ?size=320x180 canvas').toBe(0);

  const [one, tiled] = await page.evaluate(async () => {
    const lab = window.lab;
    const b64 = window.b64;
    if (!lab || !b64) throw new Error('no lab');
    return [await b64(await lab.screenshot({ width: 1920, height: 1080 })), await b64(await lab.screenshot({ width: 1920, height: 1080, tile: 512 }))];
  });
  const a = PNG.sync.read(Buffer.from(one, 'base64'));
  const b = PNG.sync.read(Buffer.from(tiled, 'base64'));
  expect([a.width, a.height, b.width, b.height]).toEqual([1920, 1080, 1920, 1080]);
  expect(Buffer.compare(a.data, b.data), '4 x 3 tiles of 512 equal one draw').toBe(0);
  let std = 0;
  let mean = 0;
  for (let i = 0; i < a.data.length; i += 4) mean += a.data[i + 1] ?? 0;
  mean /= a.data.length / 4;
  for (let i = 0; i < a.data.length; i += 4) std += ((a.data[i + 1] ?? 0) - mean) ** 2;
  expect(Math.sqrt(std / (a.data.length / 4)), 'the 1080p shot is not flat').toBeGreaterThan(8);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('a saved PNG dropped on a fresh page reopens its technique, parameters and time; a hostile one is refused', async ({ page, browser, consoleErrors }) => {
  test.setTimeout(120_000);
  await openLab(page, 'technique=tiling-voronoi&t=3.25&scale=0.8&yaw=50&view=cells&size=320x180');
  await installB64(page);
  const saved = await page.evaluate(async () => window.b64?.(await (window.lab?.screenshot({ width: 320, height: 180 }) ?? Promise.reject(new Error('no lab')))));
  const state = await page.evaluate(() => window.lab?.state());

  const fresh = await browser.newContext({ viewport: { width: 800, height: 500 } });
  const other = await fresh.newPage();
  const errors: string[] = [];
  other.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const drop = (b64: string, name: string) =>
    other.evaluate(
      ([data, n]) => {
        const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
        const dt = new DataTransfer();
        dt.items.add(new File([bytes], n, { type: 'image/png' }));
        document.getElementById('view')?.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      },
      [b64, name] as const,
    );

  // hostile and malformed view links: refused with a message, the page stays where it is
  await other.goto('/?technique=triplanar&t=1');
  await waitForLab(other);
  const hostile = [
    'javascript:alert(document.domain)',
    'data:text/html,<script>alert(1)</script>',
    `http://evil.example/?technique=triplanar#src=${'A'.repeat(50)}`,
    'not a url at all',
  ];
  const pngs = hostile.map((link) => Buffer.from(encodePng(2, 2, new Uint8Array(16).fill(200), { [VIEW_KEY]: link })));
  const damaged = Buffer.from(encodePng(2, 2, new Uint8Array(16).fill(200), { [VIEW_KEY]: 'http://127.0.0.1/?technique=triplanar' }));
  damaged[damaged.indexOf('technique') + 2] = 0x58; // the text no longer matches its checksum
  for (const png of [...pngs, damaged]) {
    await drop(png.toString('base64'), 'hostile.png');
    await expect(other.locator('#warnings')).toContainText('saved view was not opened');
    expect(other.url()).toContain('technique=triplanar&t=1');
    await other.evaluate(() => window.lab?.set({ params: {} }));
  }
  await expectRendered(other);

  await Promise.all([other.waitForURL(/technique=tiling-voronoi/), drop(saved ?? '', 'view.png')]);
  await waitForLab(other);
  const reopened = await other.evaluate(() => window.lab?.state());
  expect(reopened?.technique).toBe(state?.technique);
  expect(reopened?.params).toEqual(state?.params);
  expect(reopened?.time).toBe(3.25);
  expect(reopened?.paused).toBe(true);
  expect(errors).toEqual([]);
  await fresh.close();
  expect(consoleErrors).toEqual([]);
});

test('"open a saved PNG…" (a picked file, not a drop) reopens its view; a PNG without one is named and left alone', async ({ page, consoleErrors }) => {
  await openLab(page, 'technique=triplanar&t=1&size=320x180');
  await page.locator('.lil-gui .lil-title', { hasText: 'Save PNG & record' }).click();
  const pick = async (png: Buffer, name: string): Promise<void> => {
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.locator('.lil-gui button', { hasText: 'open a saved PNG' }).click()]);
    await chooser.setFiles({ name, mimeType: 'image/png', buffer: png });
  };
  await pick(Buffer.from(encodePng(2, 2, new Uint8Array(16).fill(90), { Software: 'another program' })), 'plain.png');
  await expect(page.locator('#warnings')).toContainText('plain.png: no view saved in this PNG');
  expect(page.url()).toContain('technique=triplanar&t=1');
  const saved = Buffer.from(encodePng(2, 2, new Uint8Array(16).fill(90), { [VIEW_KEY]: 'http://elsewhere.example/lab/?technique=tiling-voronoi&t=3.25&scale=0.8&view=cells' }));
  await Promise.all([page.waitForURL(/technique=tiling-voronoi/), pick(saved, 'view.png')]);
  await waitForLab(page);
  expect(page.url(), 'the saved query opens on this lab, not the host written in the PNG').not.toContain('elsewhere');
  const s = await page.evaluate(() => window.lab?.state());
  expect([s?.technique, s?.time, s?.params.scale, s?.params.view]).toEqual(['tiling-voronoi', 3.25, 0.8, 'cells']);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('lab.record: a 2 s, 30 fps, 320x180 WebM has exactly 60 frames of that size at i/30 s (ffprobe), encoded by WebCodecs', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  await openLab(page, 'technique=triplanar&t=1&size=320x180&gui=0');
  await installB64(page);
  const { b64, encoder } = await page.evaluate(async () => {
    let said = '';
    const blob = await (window.lab?.record({ fps: 30, seconds: 2, width: 320, height: 180, format: 'webm', onEncoder: (e) => (said = e) }) ?? Promise.reject(new Error('no lab')));
    return { b64: (await window.b64?.(blob)) ?? '', encoder: said };
  });
  expect(encoder).toMatch(/^VP[89] through WebCodecs/);
  const v = probeWebm(b64);
  expect(v.codec).toMatch(/^vp[89]$/);
  expect([v.width, v.height]).toEqual([320, 180]);
  expect(v.frames).toBe(60);
  expect(v.pts.filter((t, i) => Math.abs(t - i / 30) > 0.0005 + 1e-9), 'frames off i/30 s by more than WebM’s millisecond rounding').toEqual([]);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('lab.record png-zip: 60 PNGs, frame i is the lab at t0 + i/30', async ({ page, consoleErrors }) => {
  test.setTimeout(240_000);
  const T0 = 1.5;
  await openLab(page, `technique=triplanar&t=${T0}&size=320x180&gui=0`);
  await installB64(page);
  // no size given: the canvas's, as for a screenshot (320x180 here)
  const b64 = await page.evaluate(async () => window.b64?.(await (window.lab?.record({ fps: 30, seconds: 2, format: 'png-zip' }) ?? Promise.reject(new Error('no lab')))));
  const files = unzipSync(new Uint8Array(Buffer.from(b64 ?? '', 'base64')));
  const names = Object.keys(files).sort();
  expect(names.length).toBe(60);
  expect(names[0]).toBe('frame-00000.png');
  expect(names[59]).toBe('frame-00059.png');
  const frames = names.map((n) => PNG.sync.read(Buffer.from(files[n] ?? new Uint8Array())));
  for (const f of frames) expect([f.width, f.height]).toEqual([320, 180]);
  let changed = 0;
  for (const i of [0, 1, 29, 59]) {
    const lab = await page.evaluate(async (t) => {
      await window.lab?.set({ time: t });
      return window.lab?.pixels().data ?? new Uint8Array(0); // typed: see captureCanvas
    }, T0 + i / 30);
    const f = frames[i]?.data ?? Buffer.alloc(0);
    let differ = 0;
    for (let y = 0; y < 180; y++) for (let x = 0; x < 1280; x++) if (f[y * 1280 + x] !== lab[(179 - y) * 1280 + x]) differ++;
    expect(differ, `frame ${i} against the lab at t0 + ${i}/30`).toBe(0);
  }
  for (let i = 1; i < 60; i++) if (Buffer.compare(frames[i]?.data ?? Buffer.alloc(0), frames[i - 1]?.data ?? Buffer.alloc(0)) !== 0) changed++;
  expect(changed, 'frames that differ from the one before (time moves)').toBeGreaterThan(30);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('cancelling a recording leaves no download, and the page keeps working', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  await openLab(page, 'technique=triplanar&t=1&size=320x180');
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  await page.locator('.lil-gui .lil-title', { hasText: 'Save PNG & record' }).click();
  await expect(page.locator('.capture-note')).toBeVisible();
  await expect(page.locator('.capture-note')).toContainText(/Only the shader animates.*WebM: encoded by WebCodecs/);
  await page.locator('.lil-gui .lil-controller', { hasText: 'seconds' }).locator('input').first().fill('10');
  await page.locator('.lil-gui .lil-controller', { hasText: 'seconds' }).locator('input').first().press('Enter');
  await page.locator('.lil-gui button', { hasText: /^record$/ }).click();
  const box = page.locator('#capture');
  await expect(box).toBeVisible();
  await expect(box).toContainText('animate');
  await expect(box.locator('.encoder')).toContainText(/encoder: VP[89] through WebCodecs/);
  await expect(box.locator('.count')).toContainText(/^[1-9]\d* \/ 300/);
  await box.locator('button', { hasText: 'cancel' }).click();
  await expect(box).toBeHidden();
  await page.waitForTimeout(1500);
  expect(downloads).toEqual([]);
  expect(await page.evaluate(() => window.lab?.warnings())).toEqual([]);
  const t = await page.evaluate(async () => (await window.lab?.set({ time: 2 }))?.time);
  expect(t).toBe(2);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('with an A/B split or the diff view the PNG shows what the canvas shows', async ({ page, consoleErrors }) => {
  test.setTimeout(120_000);
  for (const q of ['compare=tiling-offset&split=0.3', 'compare=tiling-voronoi&view=diff&gain=16']) {
    await openLab(page, `technique=tiling-repeat&t=2&${q}&size=320x180&gui=0`);
    await installB64(page);
    const shot = await page.evaluate(async () => window.b64?.(await (window.lab?.screenshot({ width: 320, height: 180, tile: 128 }) ?? Promise.reject(new Error('no lab')))));
    const png = PNG.sync.read(Buffer.from(shot ?? '', 'base64'));
    const canvas = await page.evaluate(() => window.lab?.pixels().data ?? new Uint8Array(0)); // typed: see captureCanvas
    let differ = 0;
    for (let y = 0; y < 180; y++) for (let x = 0; x < 1280; x++) if (png.data[y * 1280 + x] !== canvas[(179 - y) * 1280 + x]) differ++;
    expect(differ, `${q}: bytes that differ from the canvas (3 x 2 tiles)`).toBe(0);
    await expectRendered(page);
  }
  expect(consoleErrors).toEqual([]);
});

test('"Shadertoy sampler state" sets aniso=1 in one click, and the export header then has no anisotropy note', async ({ page, consoleErrors }) => {
  await openLab(page, 'technique=triplanar&t=2&size=320x180');
  expect(await page.evaluate(() => window.lab?.exportShadertoy().code)).toMatch(/Anisotropy: the lab sampled with 8x/);
  await page.locator('#panel').getByRole('button', { name: 'Shadertoy sampler state (aniso 1)' }).click();
  await expect.poll(() => page.evaluate(() => window.lab?.state().params.aniso)).toBe(1);
  await expect(page).toHaveURL(/aniso=1/);
  expect(await page.evaluate(() => window.lab?.exportShadertoy().code)).not.toMatch(/Anisotropy:/);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});
