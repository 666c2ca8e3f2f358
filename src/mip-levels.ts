// The mip-level debug palette: level i of the debug texture is filled with MIP_COLORS[i], so the
// colour on screen says which level the sampler chose. Shared by the GL texture and the legend.
export const MIP_COLORS: readonly (readonly [number, number, number])[] = [
  [255, 255, 255], // 0: finest: white, so finest-level seams jump out
  [230, 40, 40],
  [245, 140, 20],
  [240, 225, 30],
  [60, 200, 60],
  [30, 200, 200],
  [40, 90, 230],
  [150, 60, 220],
  [230, 60, 200],
  [120, 120, 120],
  [60, 60, 60],
  [20, 20, 20],
  [0, 0, 0],
];

export function mipLevelCount(width: number, height: number): number {
  return Math.floor(Math.log2(Math.max(width, height, 1))) + 1;
}

export function mipLevelSize(width: number, height: number, level: number): [number, number] {
  return [Math.max(1, width >> level), Math.max(1, height >> level)];
}

export function mipColor(level: number): readonly [number, number, number] {
  return MIP_COLORS[Math.min(level, MIP_COLORS.length - 1)] ?? [0, 0, 0];
}
