// Architecture rules for src/ (README "Layout"): checked by `npx depcruise src` and by `npm test`.
// dependency-cruiser sees imports only; tests/webgl-layer.test.ts checks that no module outside
// src/gl/ calls the WebGL API through a context it was handed.
/** @type {import('dependency-cruiser').IConfiguration} */
module.exports = {
  forbidden: [
    {
      name: 'no-cycles',
      comment: 'A module must not reach itself through its imports: collaborators are passed in, not imported back.',
      severity: 'error',
      from: { path: '^src/' },
      to: { circular: true },
    },
    {
      name: 'webgl-only-in-gl',
      comment: 'Only src/gl/ talks to WebGL, and twgl.js is how it does.',
      severity: 'error',
      from: { path: '^src/', pathNot: '^src/gl/' },
      to: { path: '(^|/)node_modules/twgl\\.js/' },
    },
    {
      name: 'lil-gui-only-in-gui',
      comment: 'Only src/gui/ builds lil-gui controls.',
      severity: 'error',
      from: { path: '^src/', pathNot: '^src/gui/' },
      to: { path: '(^|/)node_modules/lil-gui/' },
    },
    {
      name: 'shaders-are-pure',
      comment: 'src/shaders/ is string code that runs in Node: no GL, GUI, app, editor or DOM-bound modules.',
      severity: 'error',
      from: { path: '^src/shaders/' },
      to: { path: ['^src/(gl|gui|app)/', '^src/main\\.ts$', '(^|/)node_modules/(twgl\\.js|lil-gui|codemirror|@codemirror)/'] },
    },
    {
      name: 'gl-below-app',
      comment: 'The GL layer is a library for the app: it never imports the app, the GUI or the entry point.',
      severity: 'error',
      from: { path: '^src/gl/' },
      to: { path: ['^src/(app|gui)/', '^src/main\\.ts$'] },
    },
    {
      name: 'not-to-unresolvable',
      comment: 'An import that resolves to nothing is a typo or a missing dependency.',
      severity: 'error',
      from: { path: '^src/' },
      // virtual: modules are served by our own Vite plugins (src/dev-server/shader-sources.ts)
      to: { couldNotResolve: true, pathNot: '^virtual:' },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    // `import type` counts: a type-only import back into a module is still a cycle of knowledge
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
    enhancedResolveOptions: { exportsFields: ['exports'], conditionNames: ['import', 'require', 'node', 'default', 'types'] },
    exclude: { path: ['\\.d\\.ts$'] },
  },
};
