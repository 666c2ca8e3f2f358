// programKey: sources that differ only in comments or trailing spaces share a program; anything else does not.
import { describe, expect, it } from 'vitest';
import { programKey } from '../src/shaders/program-key';

describe('programKey', () => {
  const base = 'void mainImage(out vec4 o, in vec2 p) {\n    o = vec4(1.0); // white\n}\n';
  it('ignores comments and trailing spaces, keeps every line break', () => {
    expect(programKey(base)).toBe(programKey('void mainImage(out vec4 o, in vec2 p) {\n    o = vec4(1.0); // white, typed more x\n}\n'));
    expect(programKey(base)).toBe(programKey('void mainImage(out vec4 o, in vec2 p) {   \n    o = vec4(1.0);\n}\n'));
    expect(programKey('a /* one\ntwo */ b')).toBe('a\n b');
    expect(programKey('a/* x */b')).toBe('a b'); // a comment still separates tokens
    // a comment typed on a new last line of a file: the blank lines before the next #line (or the end) do not count
    expect(programKey(`#line 1 1\n${base}\n// x\n#line 1 2\nfloat g;`)).toBe(programKey(`#line 1 1\n${base}#line 1 2\nfloat g;`));
    expect(programKey(`${base}\n// typed at the end`)).toBe(programKey(base));
    expect(programKey('a /* one\ntwo */ b')).not.toBe(programKey('a /* one two */ b')); // a line fewer: #line numbers move
  });
  it('tells apart sources that compile differently', () => {
    expect(programKey(base)).not.toBe(programKey(base.replace('1.0', '0.5')));
    expect(programKey(base)).not.toBe(programKey(base.replace('{\n', '{\n\n'))); // a new line moves the lines after it
    expect(programKey('#define A 1 // x\nfloat f = A;')).not.toBe(programKey('#define A 2 // x\nfloat f = A;'));
    // a line continuation can pull the next line into a comment: such a source keys as it is
    const cont = '// note \\\nfloat f = 1.0;';
    expect(programKey(cont)).toBe(cont);
  });
});
