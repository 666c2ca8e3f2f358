// Where a recording's frames go, one RGBA frame at a time: a zip of PNGs, WebCodecs, MediaRecorder.

export interface Sink {
  /** Which encoder makes the file, in words for the progress box. */
  encoder: string;
  add(rgba: Uint8Array, i: number): Promise<void>;
  finish(): Promise<Blob>;
  cancel(): Promise<void>;
}
