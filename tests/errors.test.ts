import { describe, expect, it } from 'vitest';
import { parseCompileLog } from '../src/shaders/errors';

describe('parseCompileLog', () => {
  const files = ['<prelude>', 'techniques/t.glsl', 'lib/a.glsl'];
  it('maps source-string numbers to files', () => {
    const log = "ERROR: 2:14: 'foo' : undeclared identifier\nERROR: 1:3: '' : syntax error\n2 compilation errors.  No code generated.";
    expect(parseCompileLog(log, files)).toEqual([
      { file: 'lib/a.glsl', line: 14, message: "'foo' : undeclared identifier" },
      { file: 'techniques/t.glsl', line: 3, message: "'' : syntax error" },
    ]);
  });
  it('keeps unparseable lines instead of dropping them', () => {
    expect(parseCompileLog('something odd', files)).toEqual([{ file: 'techniques/t.glsl', line: 0, message: 'something odd' }]);
  });
  it('ignores warnings', () => {
    expect(parseCompileLog('WARNING: 1:2: unused', files)).toEqual([]);
  });
});
