// Statistics shared by the Node scripts (the page's own is summarize() in src/gl/timer.ts).

/** Median of a list of numbers; NaN for an empty list. */
export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  if (s.length === 0) return NaN;
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
}
