// A technique switch keeps shared settings; a channel past iChannel0 only where it has the same role.
import { describe, expect, it } from 'vitest';
import { carryOver } from '../src/params';
import { findTechnique } from '../src/techniques';

const params = (slug: string) => {
  const t = findTechnique(slug);
  if (!t) throw new Error(slug);
  return t.params;
};

describe('carryOver', () => {
  it("does not put triplanar's normal map into tiling-virtual's index channel", () => {
    const tri = carryOver(params('triplanar'), { ch0: 'bricks', ch1: 'stones-normal', scale: 0.7 });
    const virt = carryOver(params('tiling-virtual'), tri, params('triplanar'));
    expect(virt.ch1).toBe(params('tiling-virtual').find((p) => p.name === 'ch1')?.default);
    expect(virt.ch1).not.toBe('stones-normal');
    // the material and the shared settings do carry
    expect(virt.ch0).toBe('bricks');
    expect(virt.scale).toBe(0.7);
  });
  it('keeps a channel both techniques use alike (biplanar and triplanar: the normal map)', () => {
    const tri = carryOver(params('triplanar'), { ch1: 'noise' });
    expect(carryOver(params('biplanar'), tri, params('triplanar')).ch1).toBe('noise');
  });
  it('without the list the values came from, carries every valid same-named value (as before)', () => {
    expect(carryOver(params('tiling-virtual'), { ch1: 'stones-normal' }).ch1).toBe('stones-normal');
  });
});
