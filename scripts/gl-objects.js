// Counts live WebGL2 objects by kind: wraps every create*/delete* pair of WebGL2RenderingContext's
// prototype before the page's own scripts run (page.addInitScript({ path })). A browser script,
// shared by e2e/leaks.spec.ts and scripts/soak.mjs; window.__glObjects() returns the counts.
(() => {
  const KINDS = {
    Program: 'programs', Shader: 'shaders', Texture: 'textures', Framebuffer: 'framebuffers', Renderbuffer: 'renderbuffers',
    Buffer: 'buffers', Sampler: 'samplers', Query: 'queries', VertexArray: 'vaos', TransformFeedback: 'transformFeedbacks',
  };
  const proto = window.WebGL2RenderingContext && WebGL2RenderingContext.prototype;
  const live = {};
  const made = {};
  const alive = new WeakSet(); // created here and not deleted yet (a second delete does not count)
  const pairs = Object.entries(KINDS).map(([kind, name]) => [`create${kind}`, `delete${kind}`, name]);
  pairs.push(['fenceSync', 'deleteSync', 'syncs']);
  for (const [createName, deleteName, name] of pairs) {
    live[name] = 0;
    made[name] = 0;
    const create = proto && proto[createName];
    const remove = proto && proto[deleteName];
    if (!create || !remove) continue;
    proto[createName] = function (...args) {
      const o = create.apply(this, args);
      if (o) {
        alive.add(o);
        live[name]++;
        made[name]++;
      }
      return o;
    };
    proto[deleteName] = function (o, ...args) {
      if (o && alive.has(o)) {
        alive.delete(o);
        live[name]--;
      }
      return remove.call(this, o, ...args);
    };
  }
  window.__glObjects = () => ({ live: { ...live }, made: { ...made }, total: Object.values(live).reduce((a, b) => a + b, 0) });
})();
