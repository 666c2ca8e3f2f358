# Headless Chromium on the GPU machine: serve the built lab (python3 http.server), drive Chromium over
# the DevTools pipe with each flag set, and record per flag set the renderer string, Chromium's own
# view of the GPU (SystemInfo.getInfo: devices, feature status, GL strings) and the GPU-related
# errors it printed. Where the renderer names NVIDIA: lab.measure() for every technique at 1920x1080
# and 3840x2160 (the view and parameters the native harness uses), and the responsiveness figures
# of `npm run bench` that need no dev server. Standard-library Python only (the GPU machine has no
# Node).
#   python3 chromium-probe.py <dist> <out> <chromium> <nvidia_icd.json> <layer dir>
#   PROBE_ONLY=<try name>   run one flag set;   PROBE_REACHED=<regex>   what counts as reaching the
#   GPU (default NVIDIA; a local check against SwiftShader passes SwiftShader);  PROBE_SIZES,
#   PROBE_DRAWS, PROBE_RUNS   smaller runs for that check
import functools, http.server, json, os, re, socketserver, subprocess, sys, threading, time

DIST, OUT, CHROME = sys.argv[1], sys.argv[2], sys.argv[3]
VK_ICD, LAYER = sys.argv[4], sys.argv[5]
PORT = int(os.environ.get('PROBE_PORT', '8765'))
REACHED = re.compile(os.environ.get('PROBE_REACHED', 'NVIDIA'))
RUNS = int(os.environ.get('PROBE_RUNS', '5'))


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *a):
        pass


socketserver.ThreadingTCPServer.allow_reuse_address = True
srv = socketserver.ThreadingTCPServer(('127.0.0.1', PORT), functools.partial(Quiet, directory=DIST))
threading.Thread(target=srv.serve_forever, daemon=True).start()
BASE_URL = f'http://127.0.0.1:{PORT}/'
# the same lab built without minifying (chromium-prepare.sh), served beside it: the CPU profiles'
# function names are readable there; the figures above all come from the shipped (minified) build
NAMES = DIST.rstrip('/') + '-names'
NAMES_URL = None
if os.path.isdir(NAMES):
    srv2 = socketserver.ThreadingTCPServer(('127.0.0.1', PORT + 1), functools.partial(Quiet, directory=NAMES))
    threading.Thread(target=srv2.serve_forever, daemon=True).start()
    NAMES_URL = f'http://127.0.0.1:{PORT + 1}/'


class Chrome:
    """One Chromium process driven over --remote-debugging-pipe (fd 3 in, fd 4 out, NUL-framed JSON)."""

    def __init__(self, flags, env, tag):
        r3, w3 = os.pipe()
        r4, w4 = os.pipe()
        a, b = os.dup(r3), os.dup(w4)

        def pre():
            os.dup2(a, 3)
            os.dup2(b, 4)

        self.errfile = f'{OUT}/chrome-{tag}.err'
        err = open(self.errfile, 'w')
        self.p = subprocess.Popen([CHROME, '--remote-debugging-pipe', *flags, 'about:blank'], preexec_fn=pre,
                                  stderr=err, stdout=err, close_fds=False, env=env)
        os.close(r3); os.close(w4); os.close(a); os.close(b)
        self.wf = os.fdopen(w3, 'wb', buffering=0)
        self.rf = os.fdopen(r4, 'rb', buffering=0)
        self.buf = b''
        self.n = 0
        self.sid = None

    def send(self, method, params=None, session=None):
        self.n += 1
        m = {'id': self.n, 'method': method, 'params': params or {}}
        if session:
            m['sessionId'] = session
        self.wf.write(json.dumps(m).encode() + b'\0')
        return self.n

    def recv(self, i, timeout):
        t0 = time.time()
        while True:
            while b'\0' in self.buf:
                msg, self.buf = self.buf.split(b'\0', 1)
                d = json.loads(msg)
                if d.get('id') == i:
                    return d
            if time.time() - t0 > timeout:
                raise TimeoutError(f'no answer in {timeout} s')
            c = self.rf.read(65536)
            if not c:
                raise EOFError('chrome closed the pipe')
            self.buf += c

    def call(self, method, params=None, timeout=60, session=None):
        return self.recv(self.send(method, params, session), timeout)

    def open(self, url, timeout=60):
        tid = self.call('Target.createTarget', {'url': url}, timeout)['result']['targetId']
        self.sid = self.call('Target.attachToTarget', {'targetId': tid, 'flatten': True}, timeout)['result']['sessionId']

    def navigate(self, url, timeout=60):
        self.call('Page.navigate', {'url': url}, timeout, self.sid)

    def eval(self, expr, timeout=120):
        """The value of a page expression (awaited); raises with the page's exception text."""
        t0 = time.time()
        while True:
            r = self.call('Runtime.evaluate', {'expression': expr, 'awaitPromise': True, 'returnByValue': True}, timeout, self.sid)
            exc = r.get('result', {}).get('exceptionDetails')
            if 'error' not in r and not exc:
                return r['result']['result'].get('value')
            # the context can vanish under a navigation: try again, within the time left
            if time.time() - t0 > timeout:
                raise RuntimeError(json.dumps(exc or r.get('error'))[:400])
            time.sleep(0.5)

    def close(self):
        try:
            self.send('Browser.close')
        except Exception:
            pass
        try:
            self.p.wait(10)
        except Exception:
            self.p.kill()


def gpu_errors(path, limit=25):
    """Chromium's own GPU complaints: ERROR/WARNING lines naming the GPU stack, deduplicated."""
    pat = re.compile(r'gpu|angle|vulkan|egl|gles|webgl|swiftshader|viz|context', re.I)
    seen, out = set(), []
    try:
        lines = open(path, errors='replace').read().splitlines()
    except OSError:
        return []
    for line in lines:
        if not re.search(r':(ERROR|WARNING|FATAL):|error|failed', line, re.I) or not pat.search(line):
            continue
        key = re.sub(r'^\[[^\]]*\]\s*', '', line)[:240]
        if key in seen:
            continue
        seen.add(key)
        out.append(key)
        if len(out) >= limit:
            break
    return out


def sysinfo(c):
    try:
        g = c.call('SystemInfo.getInfo', timeout=30).get('result', {}).get('gpu', {})
    except Exception as e:
        return {'error': str(e)}
    aux = g.get('auxAttributes', {})
    keep = ('glRenderer', 'glVendor', 'glVersion', 'glImplementationParts', 'displayType', 'inProcessGpu',
            'passthroughCmdDecoder', 'sandboxed', 'softwareRendering', 'skiaBackendType', 'gpuCompositingDisabled')
    return {
        'devices': [{k: d.get(k) for k in ('vendorString', 'deviceString', 'driverVendor', 'driverVersion')} for d in g.get('devices', [])],
        'featureStatus': {k: v for k, v in g.get('featureStatus', {}).items() if re.search('webgl|gpu_compositing|rasterization|vulkan', k)},
        'aux': {k: aux[k] for k in keep if k in aux},
        'workarounds': g.get('driverBugWorkarounds', [])[:20],
    }


# Waits for window.lab; after 12 s says why it is not there (no WebGL2 is the usual reason).
READY = ("new Promise(r=>{const t0=performance.now();const f=()=>{if(window.lab)window.lab.ready.then(()=>r(window.lab.renderer()),"
         "e=>r('lab.ready failed: '+e));else if(performance.now()-t0>12000){const c=document.createElement('canvas').getContext('webgl2');"
         "r('no lab after 12 s; webgl2='+!!c+(c?' '+c.getParameter(c.RENDERER):'')+'; page: '+document.body.innerText.slice(0,200))}"
         "else setTimeout(f,100)};f()})")

# Every registry technique (user imports aside); the tiling methods with objects=dominant, as the
# native harness and the report's section 1 measure them (each method's own fetch count).
MEASURE = """(async()=>{await window.lab.ready;
const ts=window.lab.techniques().filter(t=>!t.slug.startsWith('user-'));
const params={};for(const t of ts)if(t.params.some(p=>p.name==='objects'))params[t.slug]={objects:'dominant'};
const m=await window.lab.measure({techniques:ts.map(t=>t.slug),params,reference:false,draws:%d});
return {renderer:window.lab.renderer(),m};})()"""

FIRST_FRAME = "window.lab?window.lab.ready.then(()=>performance.now()):Promise.reject(new Error('no lab yet'))"

# A bare compile+link+draw of an assembled source in a fresh context, for both expressions below:
# `sync` in place; `raf` / `spin` with KHR_parallel_shader_compile, its COMPLETION_STATUS polled once
# per animation frame (as the app does) or from a message-channel loop. The program is never-seen: a
# constant the compiled code keeps defeats the program caches of the browser, ANGLE and the driver.
BARE = """const vs='#version 300 es\\nvoid main(){vec2 p=vec2(float((gl_VertexID<<1)&2),float(gl_VertexID&2));gl_Position=vec4(p*2.0-1.0,0.0,1.0);}';
const nonce=s=>{const o=s.replace(/\\}\\s*$/,'    if (gl_FragCoord.x < -'+(1+Math.random()*1e6).toFixed(3)+') shadertoy_out_color.r = 0.5;\\n}\\n');if(o===s)throw new Error('the source does not end in a closing brace: the bare program could not be made unique');return o;};
const raf=()=>new Promise(r=>requestAnimationFrame(r));
const mc=new MessageChannel();let wake=null;mc.port1.onmessage=()=>{const w=wake;wake=null;w&&w();};
const spin=()=>new Promise(r=>{wake=r;mc.port2.postMessage(0);});
const bare=async(src,mode,w,h)=>{const c=document.createElement('canvas');c.width=w;c.height=h;const g=c.getContext('webgl2');
 const ext=g.getExtension('KHR_parallel_shader_compile');const t0=performance.now();
 const mk=(ty,s)=>{const sh=g.createShader(ty);g.shaderSource(sh,s);g.compileShader(sh);return sh;};const p=g.createProgram();
 g.attachShader(p,mk(g.VERTEX_SHADER,vs));g.attachShader(p,mk(g.FRAGMENT_SHADER,nonce(src)));g.linkProgram(p);
 let polls=0;if(mode!=='sync'&&ext){while(!g.getProgramParameter(p,0x91B1)){polls++;await (mode==='raf'?raf():spin());}}
 const linked=performance.now()-t0;
 g.useProgram(p);g.uniform3f(g.getUniformLocation(p,'iResolution'),w,h,1);g.bindVertexArray(g.createVertexArray());g.drawArrays(g.TRIANGLES,0,3);
 g.readPixels(0,0,1,1,g.RGBA,g.UNSIGNED_BYTE,new Uint8Array(4));const ms=performance.now()-t0;const ok=g.getProgramParameter(p,g.LINK_STATUS);
 g.getExtension('WEBGL_lose_context')?.loseContext();return {mode,ms:ok?ms:-1,linkedMs:linked,polls,parallel:Boolean(ext)};};
"""

# Per technique: the app's switch (compile, link, first frame drawn, a 1-pixel readPixels waits for
# it; the animation frames it spanned) beside a bare compile+link+draw of the same source.
COMPILE = """(async()=>{await window.lab.ready;
const gl=document.getElementById('view').getContext('webgl2');const px=new Uint8Array(4);
""" + BARE + """const ts=window.lab.techniques().filter(t=>!t.slug.startsWith('user-')).map(t=>t.slug);const rows=[];
for(const s of ts.concat(ts)){let frames=0,on=true;const count=()=>{if(on){frames++;requestAnimationFrame(count);}};requestAnimationFrame(count);
 const t0=performance.now();await window.lab.set({technique:s});gl.readPixels(0,0,1,1,gl.RGBA,gl.UNSIGNED_BYTE,px);
 const sw=performance.now()-t0;on=false;const src=window.lab.source();rows.push({technique:s,switchMs:sw,frames,rawMs:(await bare(src,'sync',%d,%d)).ms,errors:window.lab.errors().length});}
return rows;})()"""

# Editing the running technique's file in the page (the editor's path, no dev server): edit ->
# resolved after the next frame -> a readPixels waits for that frame.
EDIT = """(async()=>{await window.lab.set({technique:'triplanar'});const f='techniques/triplanar.glsl';
const gl=document.getElementById('view').getContext('webgl2');const px=new Uint8Array(4);
const src=%s;
const last=[...src.matchAll(/^(\\s*fragColor = )(.+);\\s*$/gm)].pop();
if(!last)return {error:'triplanar.glsl (shipped text) missing, or it has no line "fragColor = ...;"'};
const at=last.index,line=last[0];
const out=[];for(let i=0;i<%d;i++){const v0=window.lab.programVersion();const t0=performance.now();
 await window.lab.edit(f,src.slice(0,at)+last[1]+'('+last[2]+') * '+(1-i*0.01).toFixed(2)+';'+src.slice(at+line.length));
 gl.readPixels(0,0,1,1,gl.RGBA,gl.UNSIGNED_BYTE,px);out.push({ms:performance.now()-t0,swapped:window.lab.programVersion()>v0});}
await window.lab.revert(f);return {edits:out,errors:window.lab.errors().length};})()"""

# Why a switch costs what it costs: the running technique's source through the three bare paths,
# interleaved, and the animation-frame interval.
COMPILE_PATHS = """(async()=>{await window.lab.ready;
""" + BARE + """const iv=[];let last=await raf();for(let i=0;i<30;i++){const t=await raf();iv.push(t-last);last=t;}
const rows=[];
for(const tech of %s){await window.lab.set({technique:tech});const src=window.lab.source();
 for(let r=0;r<%d;r++)for(const mode of ['sync','raf','spin'])rows.push({technique:tech,...await bare(src,mode,%d,%d)});}
return {rafIntervalMs:iv,rows};})()"""

# One first visit of a technique (compile, link, first frame, a readPixels waits for it), for a profile.
SWITCH_ONE = """(async()=>{await window.lab.ready;const gl=document.getElementById('view').getContext('webgl2');
const t0=performance.now();await window.lab.set({technique:%s});gl.readPixels(0,0,1,1,gl.RGBA,gl.UNSIGNED_BYTE,new Uint8Array(4));
return performance.now()-t0;})()"""

FRAMES = "new Promise(r=>setTimeout(()=>r({...window.lab.frameStats(),isolated:self.crossOriginIsolated}),4000))"


def profile_summary(prof, n=16):
    """Self and inclusive time per function (name, file, line) of a V8 CPU profile, in ms."""
    nodes = {x['id']: x for x in prof['nodes']}
    parent = {ch: x['id'] for x in prof['nodes'] for ch in x.get('children', [])}

    def key(x):
        f = x['callFrame']
        return f"{f['functionName'] or '(anonymous)'} {f['url'].rsplit('/', 1)[-1]}:{f['lineNumber'] + 1}"
    own, incl = {}, {}
    deltas, samples = prof.get('timeDeltas', []), prof.get('samples', [])
    for i, sid in enumerate(samples):
        d = (deltas[i + 1] if i + 1 < len(deltas) else 0) / 1000
        k = key(nodes[sid])
        own[k] = own.get(k, 0) + d
        seen, j = set(), sid
        while j is not None:
            kk = key(nodes[j])
            if kk not in seen:
                incl[kk] = incl.get(kk, 0) + d
                seen.add(kk)
            j = parent.get(j)

    def top(m):
        return [[k, round(v, 2)] for k, v in sorted(m.items(), key=lambda kv: -kv[1])[:n]]
    return {'sampledMs': round(sum(own.values()), 1), 'self': top(own), 'inclusive': top(incl)}


def cpu_profile(c, expr, timeout=120):
    """The expression's value (ms) and a CPU profile of the page while it ran (100 µs sampling)."""
    c.call('Profiler.enable', {}, 30, c.sid)
    c.call('Profiler.setSamplingInterval', {'interval': 100}, 30, c.sid)
    c.call('Profiler.start', {}, 30, c.sid)
    ms = c.eval(expr, timeout)
    prof = c.call('Profiler.stop', {}, 60, c.sid)['result']['profile']
    return {'ms': ms, **profile_summary(prof)}


def profiles(c, text):
    """Where a first visit and an edit spend the page's main thread (the unminified build, gui=0; a
    page with the panel is left out: its text makes this headless build's font code abort)."""
    c.navigate(NAMES_URL + '?technique=triplanar&size=480x270&gui=0&t=2')
    time.sleep(0.3)
    c.eval(READY, 60)
    time.sleep(1.0)
    return {'switch-gui0': cpu_profile(c, SWITCH_ONE % json.dumps('tiling-hex')),
            'edit-gui0': cpu_profile(c, EDIT % (json.dumps(text), 1))}


def responsiveness(c, tag):
    """The bench figures that need no dev server, on a 480x270 canvas as bench.mjs uses. Each step
    stands alone: one that fails (or a browser that dies) leaves its error and keeps the others."""
    q = '?technique=triplanar&size=480x270&gui=0'
    out = {'size': '480x270', 'opened': 'triplanar'}

    def step(name, fn):
        try:
            out[name] = fn()
        except Exception as e:
            out[name] = {'error': str(e)}

    def first_frames():
        ff = []
        for i in range(RUNS):
            c.navigate(BASE_URL + q + f'&t={i}')
            time.sleep(0.3)
            ff.append(c.eval(FIRST_FRAME, 120))
        return ff

    def fresh():
        c.navigate(BASE_URL + q + '&t=2')
        time.sleep(0.3)
        c.eval(READY, 60)

    edit_file = os.environ.get('PROBE_EDIT_FILE', os.path.join(os.path.dirname(os.path.abspath(DIST)), 'triplanar.glsl'))
    try:
        text = open(edit_file).read()
    except OSError:
        text = ''
    techs = json.dumps(['triplanar', 'tiling-histogram'])
    step('firstFrameMs', first_frames)
    step('compile', lambda: c.eval(COMPILE % (480, 270), 300))
    step('edit', lambda: (fresh(), c.eval(EDIT % (json.dumps(text), RUNS), 120))[1])
    step('frameStats', lambda: (fresh(), c.eval(FRAMES, 60))[1])
    step('compilePaths', lambda: c.eval(COMPILE_PATHS % (techs, RUNS, 480, 270), 300))
    if NAMES_URL:
        step('profiles', lambda: profiles(c, text))
    return out

base = ['--headless=shell', '--no-sandbox', '--no-zygote', '--disable-dev-shm-usage', '--ignore-gpu-blocklist',
        '--disable-gpu-sandbox', '--disable-background-networking', '--use-gl=angle', '--enable-logging=stderr', '--v=0']
VK = {'VK_DRIVER_FILES': VK_ICD}
LAY = {'VK_DRIVER_FILES': VK_ICD, 'VK_ADD_IMPLICIT_LAYER_PATH': LAYER}
tries = [
    ('vulkan', VK, ['--use-angle=vulkan', '--enable-features=Vulkan']),
    ('vulkan-layer', LAY, ['--use-angle=vulkan', '--enable-features=Vulkan']),
    ('vulkan-layer-native', LAY, ['--use-angle=vulkan', '--use-vulkan=native', '--enable-features=Vulkan,VulkanFromANGLE,DefaultANGLEVulkan', '--disable-vulkan-surface']),
    ('gl-egl', {}, ['--use-angle=gl-egl']),
    ('gl-egl-in-process', {}, ['--use-angle=gl-egl', '--in-process-gpu']),
    ('swiftshader', {}, ['--use-angle=swiftshader', '--enable-unsafe-swiftshader']),
]
only = os.environ.get('PROBE_ONLY')
if only:
    tries = [t for t in tries if t[0] == only]
summary = []
reached = None
# the last resorts run only while nothing has reached the GPU
FALLBACK = {'vulkan-layer-native', 'gl-egl-in-process'}
for k, (name, extra, flags) in enumerate(tries):
    if reached and name in FALLBACK:
        continue
    env = dict(os.environ)
    env.update(extra)
    t0 = time.time()
    rec = {'try': name, 'flags': flags, 'env': sorted(extra)}
    c = Chrome(base + flags + [f'--user-data-dir=/tmp/u{k}'], env, name)
    try:
        c.open(BASE_URL + '?technique=triplanar&t=2&size=640x360&gui=0')
        rec['renderer'] = c.eval(READY, 60)
    except Exception as e:
        rec['renderer'] = f'failed: {e}'
    rec['gpu'] = sysinfo(c)
    c.close()
    rec['errors'] = gpu_errors(c.errfile)
    rec['seconds'] = round(time.time() - t0, 1)
    print('TRY', name, '->', rec['renderer'], f"({rec['seconds']} s)", flush=True)
    summary.append(rec)
    json.dump(summary, open(f'{OUT}/chromium-tries.json', 'w'), indent=1)
    if reached is None and isinstance(rec['renderer'], str) and REACHED.search(rec['renderer']):
        reached = (name, env, flags, k)

if reached:
    name, env, flags, k = reached
    for size in os.environ.get('PROBE_SIZES', '1920x1080,3840x2160').split(','):
        c = Chrome(base + flags + [f'--user-data-dir=/tmp/m{k}{size}'], env, f'{name}-{size}')
        try:
            c.open(BASE_URL + f'?technique=triplanar&t=2&size={size}&gui=0')
            c.eval(READY, 60)
            v = c.eval(MEASURE % int(os.environ.get('PROBE_DRAWS', '40')), 400)
        except Exception as e:
            v = {'error': str(e)}
        c.close()
        json.dump({'try': name, 'size': size, 'value': v}, open(f'{OUT}/chromium-{name}-{size}.json', 'w'))
        print('MEASURED', name, size, json.dumps(v)[:300], flush=True)
    c = Chrome(base + flags + [f'--user-data-dir=/tmp/b{k}'], env, f'{name}-bench')
    try:
        c.open(BASE_URL + '?technique=triplanar&size=480x270&gui=0')
        c.eval(READY, 60)
        v = responsiveness(c, name)
    except Exception as e:
        v = {'error': str(e)}
    c.close()
    json.dump({'try': name, 'value': v}, open(f'{OUT}/chromium-{name}-bench.json', 'w'))
    print('BENCH', name, json.dumps(v)[:600], flush=True)
