// Pointer input: Shadertoy's iMouse (pixels, origin bottom-left) and the orbit camera (drag rotates,
// wheel zooms). iMouse: xy = position while a button is down (kept after release); |zw| = where the
// click started; z > 0 while down; w > 0 only in the frame the click happened.
export interface OrbitDelta {
  yaw?: number;
  pitch?: number;
  /** Multiplicative zoom factor for the distance. */
  zoom?: number;
}

export class Mouse {
  private x = 0;
  private y = 0;
  private cx = 0;
  private cy = 0;
  private down = false;
  private clickedThisFrame = false;
  private lastClient: [number, number] | null = null;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly onOrbit: (d: OrbitDelta) => void,
  ) {
    canvas.addEventListener('pointerdown', (e) => this.press(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.release(e));
    canvas.addEventListener('pointercancel', (e) => this.release(e));
    canvas.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
  }

  /** The iMouse value for this frame; call once per frame (the click flag lasts one frame). */
  uniform(): [number, number, number, number] {
    const v = this.peek();
    this.clickedThisFrame = false;
    return v;
  }

  /** The iMouse value the next frame will get, without using up the click flag. */
  peek(): [number, number, number, number] {
    const neg = (v: number): number => (v === 0 ? 0 : -v); // never -0: iMouse starts as (0, 0, 0, 0)
    const z = this.down ? this.cx : neg(this.cx);
    const w = this.clickedThisFrame ? this.cy : neg(this.cy);
    return [this.x, this.y, z, w];
  }

  private toPixels(e: PointerEvent): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    const sx = this.canvas.width / Math.max(r.width, 1);
    const sy = this.canvas.height / Math.max(r.height, 1);
    return [(e.clientX - r.left) * sx, this.canvas.height - (e.clientY - r.top) * sy];
  }

  private press(e: PointerEvent): void {
    if (e.button !== 0) return;
    this.canvas.setPointerCapture(e.pointerId);
    [this.x, this.y] = this.toPixels(e);
    [this.cx, this.cy] = [this.x, this.y];
    this.down = true;
    this.clickedThisFrame = true;
    this.lastClient = [e.clientX, e.clientY];
  }

  private move(e: PointerEvent): void {
    if (!this.down || !this.lastClient) return;
    [this.x, this.y] = this.toPixels(e);
    const dx = e.clientX - this.lastClient[0];
    const dy = e.clientY - this.lastClient[1];
    this.lastClient = [e.clientX, e.clientY];
    if (dx !== 0 || dy !== 0) this.onOrbit({ yaw: -dx * 0.4, pitch: dy * 0.3 });
  }

  private release(e: PointerEvent): void {
    if (!this.down) return;
    this.down = false;
    this.lastClient = null;
    if (this.canvas.hasPointerCapture(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
  }

  private wheel(e: WheelEvent): void {
    e.preventDefault();
    this.onOrbit({ zoom: Math.exp(Math.max(-200, Math.min(200, e.deltaY)) * 0.0015) });
  }
}
