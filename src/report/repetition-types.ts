// The repetition section's data (page-repetition.ts measures it, markdown-repetition.ts writes it),
// apart from the page code so types.ts can name it without an import cycle.
export interface RepetitionRow {
  texture: string;
  technique: string;
  blend?: string;
  phase: number;
  grid: number;
  features: number;
  /** The chance level of the features search this row used (rotation-aware for rotating methods). */
  featuresChance: number;
  /** Luminance std over the plain repeat's on the same texture. */
  contrast: number;
  /** Wasserstein-1 between this image's luminance histogram and the plain repeat's, in levels. */
  w1: number;
  fetches: number;
  table: number;
  ms: number;
  /** Median time over the plain repeat's in the same interleaved measurement. */
  vsRepeat: number;
}

/** Per texture, what explains the targets that are missed (same view and measures as the rows). */
export interface RepetitionWhy {
  texture: string;
  /** tiling-histogram at variation = 0 (three identical copies, so only the tables act) and magnified (top view at the closest distance, 1.5). */
  histogramAt0: { contrast: number; w1: number };
  histogramMagnified: { contrast: number; w1: number };
  /** tiling-hex with a stronger contrast gain than its default (0.7, Mikkelsen's for colour). */
  hexGain: { gain: number; contrast: number; w1: number };
  /** tiling-hex without the contrast gain (0.5; absent from older reports). */
  hexNoGain?: { gain: number; contrast: number; w1: number };
}

export interface RepetitionData {
  lagPx: number;
  rows: RepetitionRow[];
  why?: RepetitionWhy[];
}
