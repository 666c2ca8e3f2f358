// The module src/dev-server/shader-sources.ts serves: every shader file's text by its path under shaders/.
declare module 'virtual:shader-sources' {
  const sources: Record<string, string>;
  export default sources;
}
