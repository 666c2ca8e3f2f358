import { mkdirSync, mkdtempSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { checkShaderPath } from '../src/dev-server/save-endpoint';

const root = mkdtempSync(join(tmpdir(), 'lab-shaders-'));
const shaders = join(root, 'shaders');
mkdirSync(join(shaders, 'lib'), { recursive: true });
mkdirSync(join(root, 'outside'));
writeFileSync(join(root, 'outside', 'x.glsl'), '');
symlinkSync(join(root, 'outside'), join(shaders, 'escape'));
symlinkSync(join(root, 'outside', 'x.glsl'), join(shaders, 'lib', 'link.glsl'));

describe('checkShaderPath', () => {
  it('accepts plain paths inside shaders/', () => {
    expect(checkShaderPath(shaders, 'lib/a.glsl')).toEqual({ ok: true, file: join(shaders, 'lib', 'a.glsl') });
    expect(checkShaderPath(shaders, 'new.glsl')).toMatchObject({ ok: true });
  });
  it.each([
    ['../x.glsl'],
    ['lib/../../x.glsl'],
    ['/etc/passwd.glsl'],
    [join(shaders, 'lib/a.glsl')],
    ['..%2Fx.glsl'],
    ['%2e%2e/x.glsl'],
    ['lib\\..\\..\\x.glsl'],
    ['lib/./a.glsl'],
    ['lib/a.txt'],
    ['lib/a.glsl\u0000.glsl'],
    ['escape/x.glsl'], // a folder that is a link out of the tree
    ['lib/link.glsl'], // a file that is a link
    ['missing/dir/a.glsl'],
    [''],
    [42],
  ])('refuses %s', (p) => {
    expect(checkShaderPath(shaders, p).ok).toBe(false);
  });
});
