/* SPDX-License-Identifier: MIT */
/* The picture of a packing and its PNG file (see cli_png.h). The format:
 * the PNG specification (ISO/IEC 15948) for the chunks, RFC 1950 for the
 * zlib stream inside IDAT, RFC 1951 section 3.2.4 for its stored blocks. */
#define _POSIX_C_SOURCE 200809L

#include "cli_png.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- checksums ---- */

/* CRC-32 of PNG chunks (and of zip, gzip): the reflected polynomial
 * 0xEDB88320, register started at and finally xor-ed with 0xFFFFFFFF.
 * crc_update takes and returns the register without the final xor. Bit by
 * bit, without a table (no state shared between threads; a picture's 2 MB
 * take milliseconds). */
static uint32_t crc_update(uint32_t crc, const unsigned char *p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
        crc ^= p[i];
        for (int k = 0; k < 8; ++k) crc = crc & 1 ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
    }
    return crc;
}

/* Adler-32 of the zlib stream's uncompressed data (RFC 1950): two sums
 * modulo 65521, the largest prime below 2^16. */
struct adler {
    uint32_t a, b;
};

static void adler_update(struct adler *s, const unsigned char *p, size_t n) {
    for (size_t i = 0; i < n; ++i) {
        s->a = (s->a + p[i]) % 65521u;
        s->b = (s->b + s->a) % 65521u;
    }
}

/* ---- chunks ---- */

static void put32(unsigned char *p, uint32_t v) {
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

/* A chunk: its length, type, data and the CRC-32 of type and data. */
static void chunk(FILE *out, const char type[4], const unsigned char *data, size_t n) {
    unsigned char head[8], tail[4];
    put32(head, (uint32_t)n);
    memcpy(head + 4, type, 4);
    uint32_t crc = crc_update(0xFFFFFFFFu, head + 4, 4);
    crc = crc_update(crc, data, n);
    put32(tail, crc ^ 0xFFFFFFFFu);
    fwrite(head, 1, 8, out);
    if (n) fwrite(data, 1, n, out);
    fwrite(tail, 1, 4, out);
}

int png_write_rgb(FILE *out, int width, int height, const unsigned char *rgb) {
    if (width < 1 || height < 1 || width > (1 << 20) || height > (1 << 20)) return -1;
    /* IHDR: size, bit depth 8, colour type 2 (RGB), deflate, adaptive
     * filtering, no interlace. */
    unsigned char ihdr[13];
    put32(ihdr, (uint32_t)width);
    put32(ihdr + 4, (uint32_t)height);
    ihdr[8] = 8;
    ihdr[9] = 2;
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    chunk(out, "IHDR", ihdr, sizeof ihdr);
    /* The filtered image: each row a filter-type byte (0: none), then its
     * pixels. It goes into one zlib stream: the header 0x78 0x01 (deflate,
     * 32K window; 0x7801 is a multiple of 31, as RFC 1950 requires), stored
     * blocks of at most 65535 bytes (a byte with BFINAL in bit 0 and BTYPE
     * 00, then LEN and its one's complement NLEN, little-endian), and the
     * Adler-32 of the filtered image, big-endian. */
    const size_t row = 1 + 3 * (size_t)width, raw = row * (size_t)height;
    const size_t blocks = (raw + 65534) / 65535;
    const size_t total = 2 + raw + 5 * blocks + 4;
    unsigned char *z = malloc(total);
    if (!z) return -2;
    size_t w = 0, done = 0; /* bytes of z written, of the filtered image stored */
    struct adler sum = {1, 0};
    z[w++] = 0x78;
    z[w++] = 0x01;
    for (size_t b = 0; b < blocks; ++b) {
        const size_t len = raw - done < 65535 ? raw - done : 65535;
        z[w++] = b + 1 == blocks ? 1 : 0;
        z[w++] = (unsigned char)(len & 0xFF);
        z[w++] = (unsigned char)(len >> 8);
        z[w++] = (unsigned char)(~len & 0xFF);
        z[w++] = (unsigned char)((~len >> 8) & 0xFF);
        for (size_t k = 0; k < len; ++k, ++done) { /* byte `done` of the filtered image */
            const size_t y = done / row, x = done % row;
            z[w++] = x == 0 ? 0 : rgb[y * 3 * (size_t)width + (x - 1)];
        }
        adler_update(&sum, z + w - len, len);
    }
    put32(z + w, (sum.b << 16) | sum.a);
    w += 4;
    chunk(out, "IDAT", z, w);
    free(z);
    chunk(out, "IEND", NULL, 0);
    return 0;
}

/* ---- the picture ---- */

/* The colour of t in [0, 1] on a ramp blue, cyan, green, yellow, red. */
static void ramp(double t, double rgb[3]) {
    static const double stops[5][3] = {{0.17, 0.30, 0.85}, {0.10, 0.75, 0.85}, {0.20, 0.75, 0.25},
                                       {0.95, 0.85, 0.15}, {0.85, 0.15, 0.10}};
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    const double s = t * 4;
    const int i = s >= 4 ? 3 : (int)s;
    const double f = s - i;
    for (int c = 0; c < 3; ++c) rgb[c] = stops[i][c] + f * (stops[i + 1][c] - stops[i][c]);
}

struct disc {
    double x, y, z, r;
};

static int by_depth(const void *a, const void *b) {
    const double za = ((const struct disc *)a)->z, zb = ((const struct disc *)b)->z;
    return (za > zb) - (za < zb);
}

/* One disc at (cx, cy) of radius rad in pixels, clipped to the box's
 * square [x0, x1) x [x0, x1). */
static void draw_disc(unsigned char *rgb, int size, double cx, double cy, double rad, const double colour[3],
                      int x0, int x1) {
    /* The light: from the upper left and in front, unit length. */
    const double lx = -0.45, ly = -0.45, lz = 0.77;
    int ya = (int)floor(cy - rad), yb = (int)ceil(cy + rad), xa = (int)floor(cx - rad), xb = (int)ceil(cx + rad);
    ya = ya < x0 ? x0 : ya;
    xa = xa < x0 ? x0 : xa;
    yb = yb >= x1 ? x1 - 1 : yb;
    xb = xb >= x1 ? x1 - 1 : xb;
    for (int py = ya; py <= yb; ++py)
        for (int px = xa; px <= xb; ++px) {
            const double dx = (px + 0.5 - cx) / rad, dy = (py + 0.5 - cy) / rad, q = dx * dx + dy * dy;
            if (q > 1.0) continue;
            const double nz = sqrt(1.0 - q), lambert = dx * lx + dy * ly + nz * lz;
            const double shade = 0.25 + 0.75 * (lambert > 0 ? lambert : 0);
            unsigned char *p = rgb + 3 * ((size_t)py * (size_t)size + (size_t)px);
            for (int c = 0; c < 3; ++c) {
                const double v = 255.0 * colour[c] * shade;
                p[c] = (unsigned char)(v > 255 ? 255 : v);
            }
        }
}

void picture_draw(unsigned char *rgb, int size, int64_t n, const double *positions, const double *radii,
                  double box) {
    memset(rgb, 255, 3 * (size_t)size * (size_t)size); /* white */
    const int margin = size / 40, x0 = margin, x1 = size - margin;
    const double scale = (x1 - x0) / box; /* pixels per unit length */
    /* The box's square: light grey, with a darker edge. */
    for (int y = x0 - 1; y <= x1; ++y)
        for (int x = x0 - 1; x <= x1; ++x) {
            const int edge = y == x0 - 1 || y == x1 || x == x0 - 1 || x == x1;
            memset(rgb + 3 * ((size_t)y * (size_t)size + (size_t)x), edge ? 120 : 235, 3);
        }
    struct disc *d = malloc((size_t)(n > 0 ? n : 1) * sizeof *d);
    if (!d) return; /* out of memory: the empty box (the caller checks memory before) */
    double rmin = radii[0], rmax = radii[0];
    for (int64_t i = 0; i < n; ++i) {
        d[i] = (struct disc){positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], radii[i]};
        rmin = radii[i] < rmin ? radii[i] : rmin;
        rmax = radii[i] > rmax ? radii[i] : rmax;
    }
    qsort(d, (size_t)n, sizeof *d, by_depth); /* far (small z) first: the nearer drawn over them */
    const double span = rmax > rmin ? log(rmax / rmin) : 0.0;
    for (int64_t i = 0; i < n; ++i) {
        double colour[3];
        ramp(span > 0 ? log(d[i].r / rmin) / span : 0.5, colour);
        /* The disc and those of its periodic images in x and y that reach into the box. */
        for (int ix = -1; ix <= 1; ++ix)
            for (int iy = -1; iy <= 1; ++iy) {
                const double x = d[i].x + ix * box, y = d[i].y + iy * box;
                if (x + d[i].r < 0 || x - d[i].r > box || y + d[i].r < 0 || y - d[i].r > box) continue;
                /* y up in the box is up in the picture: rows go down */
                draw_disc(rgb, size, x0 + x * scale, x1 - y * scale, d[i].r * scale, colour, x0, x1);
            }
    }
    free(d);
}
