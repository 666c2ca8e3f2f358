# Headless Chromium on the GPU machine: serve the built lab (python3 http.server), drive Chromium over
# the DevTools pipe with each flag set, print the renderer string, and where it names NVIDIA run
# lab.measure() at 1920x1080 and 3840x2160. Standard-library Python only (the GPU machine has no Node).
#   python3 chromium-probe.py <dist> <out> <chromium> <nvidia_icd.json> <layer dir>   (PROBE_ONLY=<try>)
import http.server, json, os, socketserver, subprocess, sys, threading, time, functools

DIST, OUT, CHROME = sys.argv[1], sys.argv[2], sys.argv[3]
PORT = 8765
handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=DIST)
class Quiet(handler.func):
    def log_message(self, *a): pass
srv = socketserver.ThreadingTCPServer(('127.0.0.1', PORT), functools.partial(Quiet, directory=DIST))
threading.Thread(target=srv.serve_forever, daemon=True).start()

def cdp(flags, url, expr, env, timeout=240, tag='x'):
    r3, w3 = os.pipe(); r4, w4 = os.pipe()
    a, b = os.dup(r3), os.dup(w4)
    def pre():
        os.dup2(a, 3); os.dup2(b, 4)
    err = open(f'{OUT}/chrome-{tag}.err', 'w')
    p = subprocess.Popen([CHROME, '--remote-debugging-pipe', *flags, 'about:blank'], preexec_fn=pre, stderr=err, stdout=err, close_fds=False, env=env)
    os.close(r3); os.close(w4); os.close(a); os.close(b)
    wf = os.fdopen(w3, 'wb', buffering=0); rf = os.fdopen(r4, 'rb', buffering=0)
    buf = [b'']; n = [0]
    def send(method, params=None, session=None):
        n[0] += 1
        m = {'id': n[0], 'method': method, 'params': params or {}}
        if session: m['sessionId'] = session
        wf.write(json.dumps(m).encode() + b'\0'); return n[0]
    def recv(i):
        t0 = time.time()
        while True:
            while b'\0' in buf[0]:
                msg, buf[0] = buf[0].split(b'\0', 1)
                d = json.loads(msg)
                if d.get('id') == i: return d
            if time.time() - t0 > timeout: raise TimeoutError(i)
            c = rf.read(65536)
            if not c: raise EOFError('chrome closed the pipe')
            buf[0] += c
    try:
        tid = recv(send('Target.createTarget', {'url': url}))['result']['targetId']
        sid = recv(send('Target.attachToTarget', {'targetId': tid, 'flatten': True}))['result']['sessionId']
        res = None
        for _ in range(40):
            res = recv(send('Runtime.evaluate', {'expression': expr, 'awaitPromise': True, 'returnByValue': True}, sid))
            if 'error' not in res and not res.get('result', {}).get('exceptionDetails'): break
            time.sleep(0.5)
        return res
    finally:
        try: send('Browser.close')
        except Exception: pass
        try: p.wait(10)
        except Exception: p.kill()

TECHS = ['triplanar', 'biplanar', 'gradients', 'ray-differentials', 'tiling-repeat', 'tiling-offset', 'tiling-voronoi', 'tiling-virtual']
PROBE = "new Promise(r=>{const f=()=>window.lab?window.lab.ready.then(()=>r(window.lab.renderer())):setTimeout(f,100);f()})"
MEASURE = ("new Promise(r=>{const f=()=>window.lab?window.lab.ready.then(async()=>r({renderer:window.lab.renderer(),"
           "m:await window.lab.measure({techniques:%s,reference:false,draws:40})})):setTimeout(f,100);f()})" % json.dumps(TECHS))
base = ['--headless=shell', '--no-sandbox', '--no-zygote', '--disable-dev-shm-usage', '--ignore-gpu-blocklist', '--disable-gpu-sandbox', '--use-gl=angle']
env0 = dict(os.environ)
vk = sys.argv[4]; lay = sys.argv[5]
tries = [
  ('vulkan', {'VK_DRIVER_FILES': vk}, ['--use-angle=vulkan', '--enable-features=Vulkan']),
  ('vulkan+layer', {'VK_DRIVER_FILES': vk, 'VK_ADD_IMPLICIT_LAYER_PATH': lay}, ['--use-angle=vulkan', '--enable-features=Vulkan']),
  ('gl-egl', {}, ['--use-angle=gl-egl']),
  ('swiftshader', {}, ['--use-angle=swiftshader', '--enable-unsafe-swiftshader']),
]
only = os.environ.get('PROBE_ONLY')
if only: tries = [t for t in tries if t[0] == only]
summary = []
for k, (name, extra, flags) in enumerate(tries):
    env = dict(env0); env.update(extra)
    url = f'http://127.0.0.1:{PORT}/?technique=triplanar&t=2&size=640x360&gui=0'
    try:
        r = cdp(base + flags + [f'--user-data-dir=/tmp/u{k}'], url, PROBE, env, 90, name)
        renderer = r.get('result', {}).get('result', {}).get('value')
    except Exception as e:
        renderer = f'failed: {e}'
    print('TRY', name, '->', renderer, flush=True)
    summary.append({'try': name, 'renderer': renderer})
    if isinstance(renderer, str) and 'NVIDIA' in renderer:
        for size in ['1920x1080', '3840x2160']:
            url = f'http://127.0.0.1:{PORT}/?technique=triplanar&t=2&size={size}&gui=0'
            try:
                r = cdp(base + flags + [f'--user-data-dir=/tmp/m{k}{size}'], url, MEASURE, env, 280, f'{name}-{size}')
                v = r.get('result', {}).get('result', {}).get('value')
            except Exception as e:
                v = {'error': str(e)}
            json.dump({'try': name, 'size': size, 'value': v}, open(f'{OUT}/chromium-{name}-{size}.json', 'w'))
            print('MEASURED', name, size, json.dumps(v)[:400], flush=True)
        break
json.dump(summary, open(f'{OUT}/chromium-tries.json', 'w'), indent=1)
