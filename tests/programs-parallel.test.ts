// Background compiles (KHR_parallel_shader_compile): with a program running, a rebuild starts the
// compile and returns; the previous program stays current until poll() finds the compile done,
// then swaps (or reports errors at file and line, keeping the previous program); a newer edit
// abandons the one in flight; without the extension builds happen in place, as before.
import { beforeEach, describe, expect, it, vi } from 'vitest';
import { Programs } from '../src/app/programs';
import type { GL } from '../src/gl/context';
import type { Technique } from '../src/techniques';

const gpu = { parallel: true, done: false, abandoned: 0 };
vi.mock('../src/gl/program', () => ({
  parallelCompile: () => gpu.parallel,
  compileProgram: (_gl: unknown, _vs: string, fs: string) =>
    fs.includes('BROKEN') ? { ok: false, stage: 'fragment', log: 'ERROR: 1:2: \'oops\' : syntax error' } : { ok: true, info: { program: { fs } } },
  startCompile: (_gl: unknown, _vs: string, fs: string) => ({ prog: { fs }, vs: {}, fs: {} }),
  compileDone: () => gpu.done,
  finishCompile: (_gl: unknown, p: { prog: { fs: string } }) =>
    p.prog.fs.includes('BROKEN') ? { ok: false, stage: 'fragment', log: "ERROR: 1:2: 'oops' : syntax error" } : { ok: true, info: { program: p.prog } },
  abandonCompile: () => void gpu.abandoned++,
  deleteProgram: () => undefined,
}));

const tech: Technique = { slug: 't', title: 't', file: 't.glsl', source: '', summary: '', fetches: 0, params: [] };
const src = (body: string): Map<string, string> => new Map([['t.glsl', `void mainImage(out vec4 c, in vec2 p) {\n  c = vec4(${body});\n}`]]);
const fsOf = (p: Programs): string => (p.current?.info.program as unknown as { fs: string }).fs;

describe('Programs: background compiles', () => {
  beforeEach(() => {
    gpu.parallel = true;
    gpu.done = false;
    gpu.abandoned = 0;
  });

  it('the first program compiles in place (nothing to keep drawing yet)', () => {
    const p = new Programs({} as GL);
    expect(p.build(tech, src('1.0'))).toBe(true);
    expect(p.compiling).toBe(false);
  });

  it('keeps the previous program current while the new one compiles, and swaps when done', () => {
    const p = new Programs({} as GL);
    p.build(tech, src('1.0'));
    const v = p.version;
    expect(p.build(tech, src('0.5'))).toBe(false);
    expect(p.compiling).toBe(true);
    expect(fsOf(p)).toContain('vec4(1.0)');
    expect(p.poll()).toBe('compiling');
    expect(fsOf(p)).toContain('vec4(1.0)');
    gpu.done = true;
    expect(p.poll()).toBe('swapped');
    expect(fsOf(p)).toContain('vec4(0.5)');
    expect(p.version).toBe(v + 1);
    expect(p.poll()).toBe('idle');
  });

  it('a failed background compile reports file and line and keeps the previous program', () => {
    const p = new Programs({} as GL);
    p.build(tech, src('1.0'));
    p.build(tech, src('BROKEN'));
    gpu.done = true;
    expect(p.poll()).toBe('failed');
    expect(p.errors).toEqual([{ file: 't.glsl', line: 2, message: "'oops' : syntax error" }]);
    expect(fsOf(p)).toContain('vec4(1.0)');
  });

  it('a newer edit abandons the compile in flight; switching back to a cached program is immediate', () => {
    const p = new Programs({} as GL);
    p.build(tech, src('1.0'));
    p.build(tech, src('0.5'));
    p.build(tech, src('0.25'));
    expect(gpu.abandoned).toBe(1);
    expect(p.build(tech, src('1.0'))).toBe(false); // the running program: no change
    expect(p.compiling).toBe(false);
    expect(gpu.abandoned).toBe(2);
  });

  it('an edit inside a comment compiles nothing, in place or in the background; the source read back is the new one', () => {
    for (const parallel of [true, false]) {
      gpu.parallel = parallel;
      const p = new Programs({} as GL);
      p.build(tech, src('1.0'));
      const [v, info] = [p.version, p.current?.info];
      const commented = new Map([['t.glsl', (src('1.0').get('t.glsl') ?? '').replace('vec4(1.0);', 'vec4(1.0); // typed')]]);
      expect(p.build(tech, commented)).toBe(false);
      expect(p.compiling).toBe(false);
      expect([p.version, p.current?.info]).toEqual([v, info]);
      expect(p.current?.code).toContain('// typed');
      expect(p.build(tech, src('0.5'))).toBe(!parallel); // code: compiles
    }
  });

  it('without the extension every build compiles in place', () => {
    gpu.parallel = false;
    const p = new Programs({} as GL);
    p.build(tech, src('1.0'));
    expect(p.build(tech, src('0.5'))).toBe(true);
    expect(p.compiling).toBe(false);
    expect(fsOf(p)).toContain('vec4(0.5)');
  });
});
