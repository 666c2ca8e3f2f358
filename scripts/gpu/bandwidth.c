/*
 * The bandwidth sweep: the page's techniques (the same sources and uniforms harness.c times) with
 * their main texture (unit 0) replaced by one far larger than the GPU's last-level cache, at texture
 * scales from magnified to strongly minified, to see whether fewer fetches (biplanar against
 * triplanar) matter more once texels must come from memory.
 *
 *   bandwidth <dir> <width> <height> <rounds> <warmup> <texsize> <scales> <techniques>
 *     <dir>         the payload harness.c reads (list.txt, <slug>.frag/.uniforms/.channels, tex/)
 *     <texsize>     side of the generated square RGBA8 texture (8192: 256 MiB, 341 MiB with mips)
 *     <scales>      comma list of u_scale values (texture repeats per world unit)
 *     <techniques>  comma list of slugs; "untextured" is always timed as the baseline
 *
 * Per technique and scale it times four texture variants, interleaved within every round:
 *   cached        a 512x512 texture of the same kind with full mips (1.3 MiB: stays in cache)
 *   cached-nomip  the same, base level only (GL_LINEAR): the filter work of big-nomip, in cache
 *   big-mip       the <texsize> texture with its full mip chain, sampled as the page samples
 *   big-nomip     the same texture with the base level only: no mip rescues the minified
 *                 footprint, the worst case for memory traffic
 * and reads back per scale the exact fetch count (the shaders' u_probe read-out) and the mean mip
 * level the filter used (u_view = mip over a texture whose levels are flat grey k * 16).
 * Two calibrations come first: the fetch rate of a shader that only fetches from a tiny texture,
 * and the rate at which texelFetch streams the big base level (each texel read once per draw).
 * The texels are a hash of their position: incompressible, so no lossless compression helps.
 * One JSON line per result on stdout.
 */
#include "gl-common.h"
#include <math.h>
#include <stdint.h>

#define MAX_TECH 16
#define MAX_SCALES 16
#define NVAR 4
static const char *VARIANTS[NVAR] = {"cached", "cached-nomip", "big-mip", "big-nomip"};
#define SMALL 512
#define CALIB_FETCHES 16
#define STREAM_FETCHES 16

static uint32_t hash32(uint32_t x) {
    x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
    return x;
}

static int levels_for(int n) { int l = 1; while (n > 1) { n >>= 1; l++; } return l; }

/* A square RGBA8 texture of hashed texels with its full mip chain. */
static GLuint hash_texture(int n, uint32_t seed) {
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexStorage2D(GL_TEXTURE_2D, levels_for(n), GL_RGBA8, n, n);
    uint32_t *row = malloc((size_t)n * 4 * 64);
    for (int y0 = 0; y0 < n; y0 += 64) {
        int rows = n - y0 < 64 ? n - y0 : 64;
        for (int y = 0; y < rows; y++)
            for (int x = 0; x < n; x++) row[(size_t)y * n + x] = hash32(seed ^ hash32((uint32_t)(y0 + y) * 65537u + (uint32_t)x)) | 0xff000000u;
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, n, rows, GL_RGBA, GL_UNSIGNED_BYTE, row);
    }
    free(row);
    glGenerateMipmap(GL_TEXTURE_2D);
    return t;
}

/* Level k is flat grey k * 16: in the mip view the albedo reads back the level the filter used. */
static GLuint mip_code_texture(int n) {
    GLuint t;
    int levels = levels_for(n);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexStorage2D(GL_TEXTURE_2D, levels, GL_RGBA8, n, n);
    unsigned char *px = malloc((size_t)n * n * 4);
    for (int k = 0, s = n; k < levels; k++, s = s > 1 ? s / 2 : 1) {
        memset(px, k * 16, (size_t)s * s * 4);
        glTexSubImage2D(GL_TEXTURE_2D, k, 0, 0, s, s, GL_RGBA, GL_UNSIGNED_BYTE, px);
    }
    free(px);
    return t;
}

static GLuint sampler(GLenum min, float aniso) {
    GLuint s;
    glGenSamplers(1, &s);
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, min);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glSamplerParameterf(s, 0x84FE /* GL_TEXTURE_MAX_ANISOTROPY_EXT */, aniso);
    return s;
}

static GLuint program(const char *fs, const char *name) {
    GLuint v = compile(GL_VERTEX_SHADER, VS, "vertex"), f = compile(GL_FRAGMENT_SHADER, fs, name);
    if (!v || !f) return 0;
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    return ok ? p : 0;
}

static void uniform1f(GLuint p, const char *name, float v) { glUseProgram(p); GLint l = glGetUniformLocation(p, name); if (l >= 0) glUniform1f(l, v); }
static void uniform1i(GLuint p, const char *name, int v) { glUseProgram(p); GLint l = glGetUniformLocation(p, name); if (l >= 0) glUniform1i(l, v); }

/* Median of n doubles (sorts a copy). */
static int cmpd(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return x < y ? -1 : x > y; }
static double median_of(const double *v, int n) {
    double *c = malloc(sizeof(double) * n);
    memcpy(c, v, sizeof(double) * n);
    qsort(c, n, sizeof(double), cmpd);
    double m = n % 2 ? c[n / 2] : 0.5 * (c[n / 2 - 1] + c[n / 2]);
    free(c);
    return m;
}

static void print_ms(const double *ms, int rounds) {
    printf("\"ms\":[");
    for (int r = 0; r < rounds; r++) printf("%s%.5f", r ? "," : "", ms[r]);
    printf("]");
}

/* ---- calibrations ---- */
static const char *PEAK_FS =
    "#version 300 es\nprecision highp float;\nuniform sampler2D t;\nout vec4 o;\n"
    "void main() { vec2 uv = gl_FragCoord.xy / 64.0; vec4 s = vec4(0.0);\n"
    "  for (int k = 0; k < 16; k++) s += textureLod(t, uv + vec2(float(k) * 0.37, float(k) * 0.11), 0.0);\n"
    "  o = s * (1.0 / 16.0); }\n";
/* texel i of the draw's run k*w*h + y*w + x, row-major over the base level: each texel read once
   while 16 * w * h <= n * n */
static const char *STREAM_FS =
    "#version 300 es\nprecision highp float;\nprecision highp int;\nuniform highp sampler2D t;\nuniform int n;\nuniform int w;\nuniform int h;\nout vec4 o;\n"
    "void main() { ivec2 p = ivec2(gl_FragCoord.xy); vec4 s = vec4(0.0); uint nn = uint(n);\n"
    "  for (int k = 0; k < 16; k++) { uint i = uint(k) * uint(w * h) + uint(p.y * w + p.x);\n"
    "    s += texelFetch(t, ivec2(int(i % nn), int((i / nn) % nn)), 0); }\n"
    "  o = s * (1.0 / 16.0); }\n";

typedef struct { GLuint prog; GLuint tex; GLuint samp; } Calib;
static void draw_calib(int i, void *ctx) {
    Calib *c = (Calib *)ctx + i;
    glUseProgram(c->prog);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, c->tex);
    glBindSampler(0, c->samp);
}

/* ---- the sweep ---- */
typedef struct {
    Tech *techs;
    int nt;
    GLuint small, big, samp_mip, samp_nomip;
} Sweep;

/* draw index 0 = untextured, then technique t (1..nt-1) x variant v */
static void bind_tech(Tech *t, GLuint unit0, GLuint samp0) {
    glUseProgram(t->prog);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, u == 0 && unit0 ? unit0 : t->tex[u]);
        glBindSampler(u, u == 0 ? samp0 : 0);
    }
}
static void draw_sweep(int i, void *ctx) {
    Sweep *s = ctx;
    if (i == 0) { bind_tech(&s->techs[0], 0, 0); return; }
    int t = 1 + (i - 1) / NVAR, v = (i - 1) % NVAR;
    GLuint tex = v < 2 ? s->small : s->big;
    bind_tech(&s->techs[t], tex, v % 2 ? s->samp_nomip : s->samp_mip);
}

/* Fetches per frame and textured pixels from the u_probe read-out; mean mip level from the mip view. */
static void read_probe(Tech *t, GLuint mipcode, GLuint samp, int width, int height, unsigned char *px, double out[4]) {
    /* the read-out exists only in the instrumented program (the page's own is not instrumented) */
    double fetches = -1, textured = -1;
    if (t->probe) {
        Tech p = *t;
        p.prog = t->probe;
        bind_tech(&p, t->tex[0], 0);
        uniform1i(t->probe, "u_probe", 1);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px);
        fetches = 0, textured = 0;
        for (long k = 0; k < (long)width * height; k++)
            if (px[k * 4 + 1] >= 128) { fetches += px[k * 4]; textured++; }
    }
    bind_tech(t, mipcode, samp);
    uniform1i(t->prog, "u_view", 1); /* VIEW_MIP: the albedo, unlit */
    glDrawArrays(GL_TRIANGLES, 0, 3);
    unsigned char *mp = px + (size_t)width * height * 4;
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, mp);
    uniform1i(t->prog, "u_view", 0);
    double lod = 0, base = 0;
    long n = 0;
    for (long k = 0; k < (long)width * height; k++) {
        if (t->probe && px[k * 4 + 1] < 128) continue; /* sky in the probe: not textured */
        double l = mp[k * 4] / 16.0;
        lod += l;
        if (l < 0.5) base++;
        n++;
    }
    out[0] = fetches;
    out[1] = textured;
    out[2] = n ? lod / n : 0;
    out[3] = n ? base / n : 0;
}

int main(int argc, char **argv) {
    if (argc < 9) die("usage: bandwidth <dir> <width> <height> <rounds> <warmup> <texsize> <scales> <techniques>");
    setvbuf(stdout, NULL, _IOLBF, 0);
    const char *dir = argv[1];
    int width = atoi(argv[2]), height = atoi(argv[3]), rounds = atoi(argv[4]), warmup = atoi(argv[5]), texsize = atoi(argv[6]);
    float scales[MAX_SCALES];
    int ns = 0;
    char *sc = strdup(argv[7]), *save = NULL;
    for (char *tok = strtok_r(sc, ",", &save); tok && ns < MAX_SCALES; tok = strtok_r(NULL, ",", &save)) scales[ns++] = strtof(tok, NULL);
    if (ns == 0 || texsize < SMALL || (texsize & (texsize - 1))) die("need scales and a power-of-two texsize >= 512");

    EGLDisplay d = open_display();
    make_context(d);
    load_timer_queries();
    GLint maxTex = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    if (texsize > maxTex) die("texsize above GL_MAX_TEXTURE_SIZE");
    int levels = levels_for(texsize);
    double bigBytes = 0;
    for (int k = 0, s = texsize; k < levels; k++, s = s > 1 ? s / 2 : 1) bigBytes += (double)s * s * 4;
    printf("{\"renderer\":\"%s\",\"version\":\"%s\",\"width\":%d,\"height\":%d,\"texSize\":%d,\"levels\":%d,\"texBytes\":%.0f,\"smallSize\":%d,\"variants\":[\"cached\",\"cached-nomip\",\"big-mip\",\"big-nomip\"]}\n",
           glGetString(GL_RENDERER), glGetString(GL_VERSION), width, height, texsize, levels, bigBytes, SMALL);

    GLuint fbo, color, vao;
    glGenFramebuffers(1, &fbo);
    glGenTextures(1, &color);
    glBindTexture(GL_TEXTURE_2D, color);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) die("framebuffer incomplete");
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glViewport(0, 0, width, height);

    fprintf(stderr, "generating %dx%d texture\n", texsize, texsize);
    GLuint big = hash_texture(texsize, 0x9e3779b9u), small = hash_texture(SMALL, 0x9e3779b9u), tiny = hash_texture(64, 7u);
    GLuint mipcode = mip_code_texture(texsize);
    GLuint samp_mip = sampler(GL_LINEAR_MIPMAP_LINEAR, 8.0f), samp_nomip = sampler(GL_LINEAR, 8.0f), samp_near = sampler(GL_NEAREST, 1.0f);
    glFinish();
    if (glGetError()) die("GL error while making the textures (out of memory?)");

    /* calibrations: fetch rate from cache; streaming rate of the big base level */
    Calib cal[2] = {{program(PEAK_FS, "peak"), tiny, samp_mip}, {program(STREAM_FS, "stream"), big, samp_near}};
    if (!cal[0].prog || !cal[1].prog) die("calibration shaders do not compile");
    uniform1i(cal[0].prog, "t", 0);
    uniform1i(cal[1].prog, "t", 0);
    uniform1i(cal[1].prog, "n", texsize);
    uniform1i(cal[1].prog, "w", width);
    uniform1i(cal[1].prog, "h", height);
    double *cms = calloc(2 * rounds, sizeof(double));
    time_interleaved(2, rounds, warmup, draw_calib, cal, cms);
    double px = (double)width * height;
    printf("{\"calib\":\"peak-fetch\",\"fetchesPerDraw\":%.0f,\"bytesPerDraw\":0,", px * CALIB_FETCHES);
    print_ms(cms, rounds);
    printf("}\n");
    /* each texel once, until the run wraps around the base level (then the unique texels are all of it) */
    double streamTexels = px * STREAM_FETCHES;
    if (streamTexels > (double)texsize * texsize) streamTexels = (double)texsize * texsize;
    printf("{\"calib\":\"stream\",\"fetchesPerDraw\":%.0f,\"bytesPerDraw\":%.0f,", px * STREAM_FETCHES, streamTexels * 4);
    print_ms(cms + rounds, rounds);
    printf("}\n");

    /* the techniques: untextured first */
    Tech techs[MAX_TECH];
    int nt = 0;
    char *names = malloc(strlen(argv[8]) + 16);
    sprintf(names, "untextured,%s", argv[8]);
    char path[1024];
    save = NULL;
    for (char *slug = strtok_r(names, ",", &save); slug && nt < MAX_TECH; slug = strtok_r(NULL, ",", &save)) {
        Tech *t = &techs[nt];
        snprintf(t->slug, sizeof t->slug, "%s", slug);
        snprintf(path, sizeof path, "%s/%s.frag", dir, slug);
        char *fs = slurp(path, NULL);
        if (!fs) { fprintf(stderr, "no %s\n", path); continue; }
        t->prog = program(fs, slug);
        free(fs);
        if (!t->prog) { printf("{\"technique\":\"%s\",\"error\":\"compile failed\"}\n", slug); continue; }
        snprintf(path, sizeof path, "%s/%s.probe.frag", dir, slug);
        char *pfs = slurp(path, NULL);
        t->probe = pfs ? program(pfs, slug) : 0;
        free(pfs);
        if (!t->probe) fprintf(stderr, "%s: no instrumented program, fetches not read\n", slug);
        snprintf(path, sizeof path, "%s/%s.uniforms", dir, slug);
        char *uni = slurp(path, NULL);
        GLuint progs[2] = {t->prog, t->probe};
        for (int q = 0; q < 2; q++) {
            if (!progs[q]) continue;
            set_uniforms(progs[q], uni ? uni : "", width, height);
            for (int u = 0; u < 4; u++) {
                char nm[16];
                snprintf(nm, sizeof nm, "iChannel%d", u);
                uniform1i(progs[q], nm, u);
            }
        }
        free(uni);
        for (int u = 0; u < 4; u++) t->tex[u] = 0;
        snprintf(path, sizeof path, "%s/%s.channels", dir, slug);
        char *ch = slurp(path, NULL), *s2 = NULL;
        for (char *line = ch ? strtok_r(ch, "\n", &s2) : NULL; line; line = strtok_r(NULL, "\n", &s2)) {
            int unit;
            char name[64];
            if (sscanf(line, "%d %63s", &unit, name) == 2 && unit >= 0 && unit < 4) t->tex[unit] = texture_named(dir, name);
        }
        free(ch);
        nt++;
    }
    if (nt < 2) die("no technique to sweep");
    Sweep sw = {techs, nt, small, big, samp_mip, samp_nomip};
    int draws = 1 + (nt - 1) * NVAR;
    double *ms = calloc((size_t)draws * rounds, sizeof(double));
    unsigned char *buf = malloc((size_t)width * height * 8);
    for (int si = 0; si < ns; si++) {
        for (int t = 1; t < nt; t++) {
            uniform1f(techs[t].prog, "u_scale", scales[si]);
            if (techs[t].probe) uniform1f(techs[t].probe, "u_scale", scales[si]);
        }
        fprintf(stderr, "scale %g\n", scales[si]);
        time_interleaved(draws, rounds, warmup, draw_sweep, &sw, ms);
        printf("{\"technique\":\"untextured\",\"scale\":%g,\"variant\":\"none\",", scales[si]);
        print_ms(ms, rounds);
        printf("}\n");
        for (int t = 1; t < nt; t++) {
            /* the fetch count does not depend on the texels: read with the page's own texture */
            double pr[4];
            read_probe(&techs[t], mipcode, samp_mip, width, height, buf, pr);
            for (int v = 0; v < NVAR; v++) {
                int i = 1 + (t - 1) * NVAR + v;
                printf("{\"technique\":\"%s\",\"scale\":%g,\"variant\":\"%s\",\"fetches\":%.0f,\"textured\":%.0f,\"lodMean\":%.3f,\"lodBaseFraction\":%.4f,\"medianMs\":%.5f,",
                       techs[t].slug, scales[si], VARIANTS[v], pr[0], pr[1], pr[2], pr[3], median_of(ms + (size_t)i * rounds, rounds));
                print_ms(ms + (size_t)i * rounds, rounds);
                printf("}\n");
            }
        }
    }
    GLenum err = glGetError();
    if (err) fprintf(stderr, "GL error 0x%x\n", err);
    return 0;
}
