// Recording where WebCodecs is missing: the page is opened with every WebCodecs constructor removed,
// so WebM goes through MediaRecorder. Its frames are re-timed to exactly i/fps and each must be the
// lab at t0 + i/fps: the recorded shader draws a bar at x = 150 px/s x iTime, found again in every
// decoded frame. The panel says which encoder runs, and cancel leaves nothing downloaded.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { expect, expectRendered, openLab, test } from './fixtures';
import { probeWebm } from './video-probe';

const WEBCODECS = ['VideoEncoder', 'VideoDecoder', 'VideoFrame', 'EncodedVideoChunk', 'AudioEncoder', 'AudioDecoder', 'AudioData', 'EncodedAudioChunk', 'ImageDecoder'];
const SPEED = 150; // px per second of iTime
const BAR = `void mainImage(out vec4 c, in vec2 p) { c = vec4(vec3(step(abs(p.x - iTime * ${SPEED}.0), 8.0)), 1.0); }`;
const T0 = 0.1;

async function openWithoutWebCodecs(page: Page): Promise<void> {
  await page.addInitScript((names) => {
    for (const n of names) delete (window as unknown as Record<string, unknown>)[n];
  }, WEBCODECS);
  await openLab(page, `technique=triplanar&t=${T0}&size=320x180`);
  expect(await page.evaluate(() => typeof window.VideoEncoder), 'WebCodecs removed').toBe('undefined');
}

/** Centre of the bright bar on the middle row of a grey 320 x 180 frame (-1: no bar). */
function barCentre(grey: Uint8Array): number {
  let sum = 0;
  let n = 0;
  for (let x = 0; x < 320; x++) if ((grey[90 * 320 + x] ?? 0) > 128) (sum += x), n++;
  return n ? sum / n : -1;
}

test('without WebCodecs, MediaRecorder records 2 s at 30 fps: 60 frames of 320x180, frame i at i/30 s showing the lab at t0 + i/30', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openWithoutWebCodecs(page);
  await page.evaluate((src) => window.lab?.edit('techniques/triplanar.glsl', src), BAR);
  expect(await page.evaluate(() => window.lab?.errors())).toEqual([]);
  const { b64, encoder } = await page.evaluate(async () => {
    let said = '';
    const blob = await (window.lab?.record({ fps: 30, seconds: 2, width: 320, height: 180, format: 'webm', onEncoder: (e) => (said = e) }) ?? Promise.reject(new Error('no lab')));
    const data = await new Promise<string>((resolve) => {
      const r = new FileReader();
      r.onload = () => resolve(String(r.result).split(',')[1] ?? '');
      r.readAsDataURL(blob);
    });
    return { b64: data, encoder: said };
  });
  expect(encoder).toMatch(/MediaRecorder/);
  const v = probeWebm(b64);
  expect(v.codec).toMatch(/^vp[89]$/);
  expect([v.width, v.height]).toEqual([320, 180]);
  expect(v.frames, 'frames ffprobe decodes').toBe(60);
  expect(v.pts.length).toBe(60);
  // WebM keeps milliseconds: each frame within half of one of its exact time
  const late = v.pts.map((t, i) => Math.abs(t - i / 30)).filter((d) => d > 0.0005 + 1e-9);
  expect(late, 'frames off i/30 s by more than WebM’s millisecond rounding').toEqual([]);
  const wrong = v.grey.map((g, i) => [i, barCentre(g), SPEED * (T0 + i / 30)] as const).filter(([, got, want]) => Math.abs(got - want) > 2);
  expect(wrong, 'frames whose bar is not where the lab draws it at t0 + i/30 ([frame, found x, expected x])').toEqual([]);
  await page.evaluate(() => window.lab?.revert('techniques/triplanar.glsl'));
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});

test('without WebCodecs the panel names MediaRecorder as the encoder; cancel downloads nothing, and the next recording downloads whole', async ({ page, consoleErrors }) => {
  test.setTimeout(180_000);
  await openWithoutWebCodecs(page);
  const downloads: string[] = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  await page.locator('.lil-gui .lil-title', { hasText: 'Save PNG & record' }).click();
  await expect(page.locator('.capture-note')).toBeVisible();
  await expect(page.locator('.capture-note')).toContainText('no WebCodecs, so MediaRecorder encodes it');
  const seconds = page.locator('.lil-gui .lil-controller', { hasText: 'seconds' }).locator('input').first();
  await seconds.fill('10');
  await seconds.press('Enter');
  const recordButton = page.locator('.lil-gui button', { hasText: /^record$/ });
  await recordButton.click();
  const box = page.locator('#capture');
  await expect(box.locator('.encoder')).toContainText('MediaRecorder (this browser has no WebCodecs)');
  await expect(box.locator('.count')).toContainText(/^[1-9]\d* \/ 300/);
  await box.locator('button', { hasText: 'cancel' }).click();
  await expect(box).toBeHidden();
  await page.waitForTimeout(1500);
  expect(downloads, 'nothing downloaded after cancel').toEqual([]);
  expect(await page.evaluate(() => window.lab?.warnings())).toEqual([]);

  // the recorder was released: half a second records and downloads 15 frames
  await seconds.fill('0.5');
  await seconds.press('Enter');
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), recordButton.click()]);
  expect(download.suggestedFilename()).toMatch(/-320x180-30fps\.webm$/);
  const v = probeWebm(readFileSync(await download.path()).toString('base64'));
  expect([v.width, v.height, v.frames]).toEqual([320, 180, 15]);
  expect(await page.evaluate(async () => (await window.lab?.set({ time: 2 }))?.time)).toBe(2);
  await expectRendered(page);
  expect(consoleErrors).toEqual([]);
});
