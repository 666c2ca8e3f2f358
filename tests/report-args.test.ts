import { describe, expect, it } from 'vitest';
import { DEFAULTS, QUICK, parseArgs } from '../src/report/args';

describe('report command-line options', () => {
  it('defaults to the committed report: 480x270, N=8, into docs', () => {
    expect(parseArgs([])).toEqual(DEFAULTS);
    expect(DEFAULTS).toMatchObject({ width: 480, height: 270, n: 8, out: 'docs' });
  });
  it('--quick is the small CI size; explicit options win over it', () => {
    expect(parseArgs(['--quick'])).toEqual({ ...DEFAULTS, ...QUICK });
    expect(parseArgs(['--size', '320x180', '--quick', '--out', '/tmp/r', '--n', '3'])).toEqual({ ...DEFAULTS, ...QUICK, width: 320, height: 180, n: 3, out: '/tmp/r' });
  });
  it('rejects bad input with the usage line', () => {
    for (const bad of [['--size', '480'], ['--size', '10x10'], ['--n', '0'], ['--n', '17'], ['--draws', '2.5'], ['--out'], ['--fast']]) {
      expect(() => parseArgs(bad), bad.join(' ')).toThrow(/usage: node scripts\/report\.mjs/);
    }
  });
});
