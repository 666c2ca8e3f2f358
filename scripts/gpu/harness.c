/*
 * GPU timing harness for the lab's assembled fragment shaders, for machines where no browser
 * reaches the GPU: EGL on the NVIDIA device platform (headless, no window system), an OpenGL ES 3
 * context, and GL_EXT_disjoint_timer_query. It draws each technique exactly as the page does (same
 * #version 300 es source, same uniforms, same textures with full mip chains, REPEAT, anisotropy)
 * into an RGBA8 framebuffer, interleaved, after warm-up, and prints one JSON line per sample set.
 *
 *   harness <dir> <width> <height> <rounds> <warmup>
 *   <dir>/list.txt           one technique slug per line
 *   <dir>/<slug>.frag        the fragment source (lab.drawState().source)
 *   <dir>/<slug>.uniforms    "name v0 v1 ..." per line; types come from glGetActiveUniform
 *   <dir>/<slug>.channels    "unit texture" per line
 *   <dir>/tex/<name>.rgba    raw RGBA8 rows, bottom row first; <name>.size holds "w h"
 */
#include "gl-common.h"

#define MAX_TECH 64

/* DrawFn for time_interleaved: technique `which`'s program and textures. */
static void bind_tech(int which, void *ctx) {
    const Tech *t = (const Tech *)ctx + which;
    glUseProgram(t->prog);
    for (int u = 0; u < 4; u++) { glActiveTexture(GL_TEXTURE0 + u); glBindTexture(GL_TEXTURE_2D, t->tex[u]); }
}

int main(int argc, char **argv) {
    if (argc < 6) die("usage: harness <dir> <width> <height> <rounds> <warmup>");
    setvbuf(stdout, NULL, _IOLBF, 0); /* one JSON line at a time, even into a pipe */
    const char *dir = argv[1];
    int width = atoi(argv[2]), height = atoi(argv[3]), rounds = atoi(argv[4]), warmup = atoi(argv[5]);
    EGLDisplay d = open_display();
    make_context(d);
    load_timer_queries();
    printf("{\"renderer\":\"%s\",\"version\":\"%s\",\"vendor\":\"%s\",\"egl_vendor\":\"%s\",\"width\":%d,\"height\":%d}\n",
           glGetString(GL_RENDERER), glGetString(GL_VERSION), glGetString(GL_VENDOR), eglQueryString(d, EGL_VENDOR), width, height);

    char path[1024];
    snprintf(path, sizeof path, "%s/list.txt", dir);
    char *list = slurp(path, NULL);
    if (!list) die("no list.txt");
    Tech techs[MAX_TECH];
    int nt = 0;
    char *save = NULL;
    for (char *slug = strtok_r(list, "\n", &save); slug && nt < MAX_TECH; slug = strtok_r(NULL, "\n", &save)) {
        Tech *t = &techs[nt];
        snprintf(t->slug, sizeof t->slug, "%s", slug);
        snprintf(path, sizeof path, "%s/%s.frag", dir, slug);
        char *fs = slurp(path, NULL);
        fprintf(stderr, "compiling %s\n", slug);
        GLuint v = compile(GL_VERTEX_SHADER, VS, "vertex"), f = fs ? compile(GL_FRAGMENT_SHADER, fs, slug) : 0;
        if (!v || !f) { printf("{\"technique\":\"%s\",\"error\":\"compile failed\"}\n", slug); continue; }
        t->prog = glCreateProgram();
        glAttachShader(t->prog, v);
        glAttachShader(t->prog, f);
        glLinkProgram(t->prog);
        snprintf(path, sizeof path, "%s/%s.uniforms", dir, slug);
        char *uni = slurp(path, NULL);
        set_uniforms(t->prog, uni ? uni : "", width, height);
        for (int u = 0; u < 4; u++) {
            char nm[16];
            snprintf(nm, sizeof nm, "iChannel%d", u);
            GLint loc = glGetUniformLocation(t->prog, nm);
            if (loc >= 0) glUniform1i(loc, u);
            t->tex[u] = 0;
        }
        snprintf(path, sizeof path, "%s/%s.channels", dir, slug);
        char *ch = slurp(path, NULL), *s2 = NULL;
        for (char *line = ch ? strtok_r(ch, "\n", &s2) : NULL; line; line = strtok_r(NULL, "\n", &s2)) {
            int unit;
            char name[64];
            if (sscanf(line, "%d %63s", &unit, name) == 2 && unit >= 0 && unit < 4) t->tex[unit] = texture_named(dir, name);
        }
        free(fs); free(uni); free(ch);
        nt++;
    }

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

    double *ms = calloc((size_t)nt * rounds, sizeof(double));
    time_interleaved(nt, rounds, warmup, bind_tech, techs, ms);
    for (int i = 0; i < nt; i++) {
        /* a look at the pixels: the image must not be flat */
        bind_tech(i, techs);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        int sw = 64, sh = 64;
        unsigned char *px = malloc(sw * sh * 4);
        glReadPixels(width / 2 - sw / 2, height / 3, sw, sh, GL_RGBA, GL_UNSIGNED_BYTE, px);
        double s = 0, s2 = 0;
        for (int k = 0; k < sw * sh; k++) { double y = 0.2126 * px[k * 4] + 0.7152 * px[k * 4 + 1] + 0.0722 * px[k * 4 + 2]; s += y; s2 += y * y; }
        double mean = s / (sw * sh), sd = s2 / (sw * sh) - mean * mean;
        free(px);
        printf("{\"technique\":\"%s\",\"width\":%d,\"height\":%d,\"lumaMean\":%.2f,\"lumaStd\":%.2f,\"ms\":[", techs[i].slug, width, height, mean, sd > 0 ? __builtin_sqrt(sd) : 0.0);
        for (int r = 0; r < rounds; r++) printf("%s%.5f", r ? "," : "", ms[i * rounds + r]);
        printf("]}\n");
    }
    GLenum err = glGetError();
    if (err) fprintf(stderr, "GL error 0x%x\n", err);
    return 0;
}
