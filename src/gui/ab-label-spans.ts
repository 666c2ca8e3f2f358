// Where the A and B labels go inside their row of the overlay column: A between the picture's left
// edge and the divider, B between the divider and the picture's right edge, each kept inside the
// row (which is the canvas column less its margin), so a label can neither cross the divider nor
// leave the column. Pure arithmetic in CSS pixels, unit-tested.

export interface SpanInput {
  /** The label row's left edge and width (page coordinates). */
  rowLeft: number;
  rowWidth: number;
  /** The canvas's left edge and width (page coordinates). */
  canvasLeft: number;
  canvasWidth: number;
  /** The divider's position across the canvas, 0..1 (1: A takes the whole picture, as in the diff view). */
  split: number;
}

/** Left edge (relative to the row) and largest width of a label; undefined when its side is too narrow to name. */
export interface Span {
  left: number;
  width: number;
}

/** Space kept between a label and the divider or the picture's edge. */
const GAP = 8;
/** Below this a label would show only an ellipsis: leave it out (its side is a sliver anyway). */
export const MIN_LABEL = 28;

export function labelSpans(i: SpanInput): { a: Span | undefined; b: Span | undefined } {
  const start = i.canvasLeft - i.rowLeft;
  const end = start + i.canvasWidth;
  const divider = start + Math.min(1, Math.max(0, i.split)) * i.canvasWidth;
  const span = (from: number, to: number): Span | undefined => {
    const left = Math.max(0, from + GAP);
    const right = Math.min(i.rowWidth, to - GAP);
    return right - left >= MIN_LABEL ? { left, width: right - left } : undefined;
  };
  return { a: span(start, divider), b: span(divider, end) };
}
