// What a compiled program depends on: its source with the comments and the spaces at line ends
// taken out, line breaks kept (so #line numbers, and with them error lines, still count), and the
// blank lines that end a file (before the next #line directive) dropped. Sources
// with the same key compile to the same program, so typing inside a comment recompiles nothing
// (on SwiftShader a new program's first draw costs about a second). A source with a line
// continuation (a backslash at a line's end, which can pull the next line into a comment) keys as
// it is.

export function programKey(code: string): string {
  if (/\\[ \t]*$/m.test(code)) return code;
  return code
    // a comment is a space (as the preprocessor sees it), or the line breaks it spans
    .replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (c) => (c.includes('\n') ? c.replace(/[^\n]/g, '') : ' '))
    .replace(/[ \t]+$/gm, '')
    // blank lines just before a #line directive or the end move no line number that counts
    .replace(/\n\n+(?=#line |$)/g, '\n');
}
