/*
 * The EGL + OpenGL ES 3 plumbing the GPU harnesses share (harness.c: the page's techniques as they
 * are; bandwidth.c: the same sources under a texture far larger than the last-level cache): a
 * headless display on the NVIDIA device platform, an ES 3 context, the timer-query entry points,
 * shader compilation, raw RGBA texture loading and "name v0 v1 ..." uniform files.
 * Static functions in a header: each harness is one translation unit, built with one gcc line.
 */
#ifndef GPU_HARNESS_COMMON_H
#define GPU_HARNESS_COMMON_H
#define EGL_EGLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static PFNGLGENQUERIESEXTPROC genQueries;
static PFNGLBEGINQUERYEXTPROC beginQuery;
static PFNGLENDQUERYEXTPROC endQuery;
static PFNGLGETQUERYOBJECTUI64VEXTPROC queryResult64;
static PFNGLDELETEQUERIESEXTPROC deleteQueries;

static void die(const char *m) { fprintf(stderr, "harness: %s\n", m); exit(1); }

static char *slurp(const char *path, long *len) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc(n + 1);
    if (fread(b, 1, n, f) != (size_t)n) die("short read");
    b[n] = 0;
    fclose(f);
    if (len) *len = n;
    return b;
}

static EGLDisplay open_display(void) {
    PFNEGLQUERYDEVICESEXTPROC queryDevices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLGETPLATFORMDISPLAYEXTPROC platformDisplay = (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLDisplay d = EGL_NO_DISPLAY;
    if (queryDevices && platformDisplay) {
        EGLDeviceEXT devs[8];
        EGLint n = 0;
        if (queryDevices(8, devs, &n) && n > 0) d = platformDisplay(EGL_PLATFORM_DEVICE_EXT, devs[0], NULL);
    }
    if (d == EGL_NO_DISPLAY) d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint maj, min;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &maj, &min)) die("no EGL display");
    return d;
}

static void make_context(EGLDisplay d) {
    const EGLint cfg_attr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
                               EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg;
    EGLint n = 0;
    if (!eglChooseConfig(d, cfg_attr, &cfg, 1, &n) || n < 1) die("no ES3 config");
    const EGLint pb[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d, cfg, pb);
    eglBindAPI(EGL_OPENGL_ES_API);
    const EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
    EGLContext c = eglCreateContext(d, cfg, EGL_NO_CONTEXT, ctx_attr);
    if (c == EGL_NO_CONTEXT) die("no ES3 context");
    if (!eglMakeCurrent(d, s, s, c)) die("make current failed");
}

static GLuint compile(GLenum type, const char *src, const char *name) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        fprintf(stderr, "compile %s: %s\n", name, log);
        return 0;
    }
    return s;
}

static const char *VS = "#version 300 es\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

typedef struct { char name[64]; GLuint tex; } Texture;
static Texture textures[32];
static int ntextures;

static GLuint texture_named(const char *dir, const char *name) {
    for (int i = 0; i < ntextures; i++) if (!strcmp(textures[i].name, name)) return textures[i].tex;
    char path[1024];
    snprintf(path, sizeof path, "%s/tex/%s.size", dir, name);
    char *size = slurp(path, NULL);
    if (!size) die("missing texture size");
    if (ntextures == (int)(sizeof textures / sizeof textures[0])) die("too many textures");
    int w = 0, h = 0;
    char kind[16] = "";
    sscanf(size, "%d %d %15s", &w, &h, kind);
    /* "float": a data table (RGBA float32 rows, as the lab's RGBA16F lookup tables), linear between
       entries, clamped, no mips; otherwise an RGBA8 image with the page's sampler state */
    int table = !strcmp(kind, "float");
    snprintf(path, sizeof path, "%s/tex/%s.%s", dir, name, table ? "f32" : "rgba");
    long len = 0;
    char *px = slurp(path, &len);
    if (!px || len != (long)w * h * 4 * (table ? 4 : 1)) die("bad texture data");
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    if (table) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, w, h, 0, GL_RGBA, GL_FLOAT, px);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexParameterf(GL_TEXTURE_2D, 0x84FE /* GL_TEXTURE_MAX_ANISOTROPY_EXT */, 8.0f); /* the app's default */
    }
    free(px);
    free(size);
    snprintf(textures[ntextures].name, sizeof textures[0].name, "%s", name);
    textures[ntextures].tex = t;
    return textures[ntextures++].tex;
}

/* prog: the program as the page draws it; probe: the same with LAB_INSTRUMENT (its u_probe read-out), 0 if none */
typedef struct { char slug[96]; GLuint prog; GLuint probe; GLuint tex[4]; } Tech;

/* Apply "name v0 v1 ..." lines to the program's active uniforms, by their declared types. */
static void set_uniforms(GLuint prog, const char *text, int width, int height) {
    glUseProgram(prog);
    char *copy = strdup(text), *save = NULL;
    for (char *line = strtok_r(copy, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char name[128];
        int off = 0;
        if (sscanf(line, "%127s%n", name, &off) != 1) continue;
        float v[16];
        int n = 0;
        char *p = line + off;
        while (n < 16) {
            char *end;
            float x = strtof(p, &end);
            if (end == p) break;
            v[n++] = x;
            p = end;
        }
        if (!strcmp(name, "iResolution")) { v[0] = (float)width; v[1] = (float)height; v[2] = 1.0f; }
        GLint loc = glGetUniformLocation(prog, name);
        if (loc < 0) {
            char arr[140];
            snprintf(arr, sizeof arr, "%s[0]", name);
            loc = glGetUniformLocation(prog, arr);
        }
        if (loc < 0) continue;
        GLint count = 0;
        glGetProgramiv(prog, GL_ACTIVE_UNIFORMS, &count);
        GLenum type = 0;
        GLint size = 0;
        for (GLint i = 0; i < count; i++) {
            char un[140];
            GLsizei l;
            glGetActiveUniform(prog, i, sizeof un, &l, &size, &type, un);
            char *br = strchr(un, '[');
            if (br) *br = 0;
            if (!strcmp(un, name)) break;
            type = 0;
        }
        switch (type) {
        case GL_FLOAT: glUniform1fv(loc, n, v); break;
        case GL_FLOAT_VEC2: glUniform2fv(loc, n / 2, v); break;
        case GL_FLOAT_VEC3: glUniform3fv(loc, n / 3, v); break;
        case GL_FLOAT_VEC4: glUniform4fv(loc, n / 4, v); break;
        case GL_INT: { GLint iv[16]; for (int i = 0; i < n; i++) iv[i] = (GLint)v[i]; glUniform1iv(loc, n, iv); break; }
        default: break;
        }
    }
    free(copy);
}

/* GL_EXT_disjoint_timer_query, which ES exposes through eglGetProcAddress only */
static void load_timer_queries(void) {
    genQueries = (PFNGLGENQUERIESEXTPROC)eglGetProcAddress("glGenQueriesEXT");
    beginQuery = (PFNGLBEGINQUERYEXTPROC)eglGetProcAddress("glBeginQueryEXT");
    endQuery = (PFNGLENDQUERYEXTPROC)eglGetProcAddress("glEndQueryEXT");
    queryResult64 = (PFNGLGETQUERYOBJECTUI64VEXTPROC)eglGetProcAddress("glGetQueryObjectui64vEXT");
    deleteQueries = (PFNGLDELETEQUERIESEXTPROC)eglGetProcAddress("glDeleteQueriesEXT");
    if (!genQueries || !beginQuery || !endQuery || !queryResult64) die("no GL_EXT_disjoint_timer_query");
}

typedef void (*DrawFn)(int which, void *ctx);

/* Time `count` draws interleaved in every round, after warm-up; ms[i * rounds + r]. */
static void time_interleaved(int count, int rounds, int warmup, DrawFn draw, void *ctx, double *ms) {
    GLuint *q = calloc(count, sizeof(GLuint));
    for (int r = -warmup; r < rounds; r++) {
        genQueries(count, q);
        for (int i = 0; i < count; i++) {
            draw(i, ctx);
            beginQuery(GL_TIME_ELAPSED_EXT, q[i]);
            glDrawArrays(GL_TRIANGLES, 0, 3);
            endQuery(GL_TIME_ELAPSED_EXT);
        }
        for (int i = 0; i < count; i++) {
            GLuint64 ns = 0;
            queryResult64(q[i], GL_QUERY_RESULT_EXT, &ns);
            if (r >= 0) ms[i * rounds + r] = ns / 1e6;
        }
        GLint disjoint = 0;
        glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
        if (disjoint && r >= 0) r--; /* a disjoint round is measured again */
        deleteQueries(count, q);
    }
    free(q);
}

#endif
