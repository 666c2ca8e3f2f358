// Compile logs -> errors as data ({file, line, message}), mapped through the source-string
// numbers the #line directives gave each file. Pure string code.
import type { SourceError } from './includes';

const LOG_LINE = /^\s*(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$/;

/**
 * Parse a GLSL info log. `files[i]` names source string i (0 = the app prelude). Lines that do not
 * look like "ERROR: s:l: msg" are kept as messages at line 0 of the entry file, so nothing is lost.
 */
export function parseCompileLog(log: string, files: readonly string[]): SourceError[] {
  const errors: SourceError[] = [];
  for (const raw of log.split(/\r?\n/)) {
    const line = raw.trim();
    if (!line || line.startsWith('WARNING')) continue;
    const m = LOG_LINE.exec(line);
    if (!m) {
      if (/^\d+ compilation errors?/.test(line)) continue;
      errors.push({ file: files[1] ?? files[0] ?? '?', line: 0, message: line });
      continue;
    }
    const index = Number(m[2]);
    errors.push({
      file: files[index] ?? `<source ${index}>`,
      line: Number(m[3]),
      message: (m[4] ?? '').trim(),
    });
  }
  return errors;
}

export function formatError(e: SourceError): string {
  return `${e.file}:${e.line}: ${e.message}`;
}
