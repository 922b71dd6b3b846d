/* SPDX-License-Identifier: MIT */
/* Text of the command line's messages (see cli_text.h). */
#define _POSIX_C_SOURCE 200809L /* strnlen */
#include "cli_text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Bytes of the UTF-8 sequence at s (at most n bytes there), 0 if it is not
 * a valid one (overlong forms, surrogates and code points above U+10FFFF
 * are not). */
static size_t utf8_length(const unsigned char *s, size_t n) {
    const unsigned c = s[0];
    size_t len;
    unsigned min;
    if (c < 0x80) return 1;
    if (c >= 0xC2 && c <= 0xDF) len = 2, min = 0x80;
    else if (c >= 0xE0 && c <= 0xEF) len = 3, min = 0x800;
    else if (c >= 0xF0 && c <= 0xF4) len = 4, min = 0x10000;
    else return 0;
    if (len > n) return 0;
    unsigned cp = c & (0x7F >> len);
    for (size_t i = 1; i < len; ++i) {
        if ((s[i] & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (s[i] & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    return len;
}

/* Control characters and bytes that are not valid UTF-8 become '?'. */
static void unprintable_to_question_marks(char *s, size_t n) {
    unsigned char *p = (unsigned char *)s;
    size_t i = 0;
    while (i < n && p[i]) {
        const size_t len = utf8_length(p + i, strnlen(s + i, n - i));
        if (len == 0 || (len == 1 && (p[i] < 0x20 || p[i] == 0x7F))) {
            p[i++] = '?';
            continue;
        }
        i += len;
    }
}

/* Where to cut s (at most keep bytes) so that no UTF-8 sequence is split. */
static size_t utf8_cut(const char *s, size_t keep) {
    size_t i = keep;
    while (i > 0 && ((unsigned char)s[i] & 0xC0) == 0x80) --i;
    return i;
}

int cli_valid_utf8(const char *s) {
    const unsigned char *p = (const unsigned char *)s;
    size_t n = strlen(s);
    while (n > 0) {
        const size_t len = utf8_length(p, n);
        if (len == 0) return 0;
        p += len;
        n -= len;
    }
    return 1;
}

/* ---- the growing message ---- */

/* Room for n more bytes and a NUL: 1, or 0 (t->failed set). */
static int reserve(struct cli_text *t, size_t n) {
    if (t->failed) return 0;
    if (t->len + n + 1 <= t->cap) return 1;
    size_t cap = t->cap ? t->cap : 128;
    while (cap < t->len + n + 1) cap *= 2;
    char *s = realloc(t->s, cap);
    if (!s) {
        t->failed = 1;
        return 0;
    }
    t->s = s;
    t->cap = cap;
    return 1;
}

void cli_text_vadd(struct cli_text *t, const char *fmt, va_list ap) {
    va_list again;
    va_copy(again, ap);
    const int n = vsnprintf(NULL, 0, fmt, ap);
    if (n >= 0 && reserve(t, (size_t)n)) {
        vsnprintf(t->s + t->len, (size_t)n + 1, fmt, again);
        unprintable_to_question_marks(t->s + t->len, (size_t)n);
        t->len += (size_t)n;
    }
    va_end(again);
}

void cli_text_add(struct cli_text *t, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    cli_text_vadd(t, fmt, ap);
    va_end(ap);
}

void cli_text_add_bytes(struct cli_text *t, const char *s, size_t n) {
    n = strnlen(s, n);
    if (!reserve(t, n)) return;
    memcpy(t->s + t->len, s, n);
    t->s[t->len + n] = '\0';
    unprintable_to_question_marks(t->s + t->len, n);
    t->len += n;
}

const char *cli_text_str(const struct cli_text *t) {
    if (t->failed) return "out of memory";
    return t->s ? t->s : "";
}

int cli_text_empty(const struct cli_text *t) { return !t->failed && t->len == 0; }

void cli_text_clear(struct cli_text *t) {
    t->len = 0;
    t->failed = 0;
    if (t->s) t->s[0] = '\0';
}

void cli_text_free(struct cli_text *t) {
    free(t->s);
    t->s = NULL;
    t->len = t->cap = 0;
    t->failed = 0;
}

char *cli_text_take(struct cli_text *t) {
    const char *s = cli_text_str(t);
    const size_t n = strlen(s) + 1;
    char *out = malloc(n);
    if (out) memcpy(out, s, n);
    cli_text_clear(t);
    return out;
}

/* ---- values and paths shown in a message ---- */

const char *cli_printable(const char *text, char *buf, size_t size) {
    const size_t n = strlen(text);
    const size_t keep = n < size ? n : utf8_cut(text, size - 4);
    memcpy(buf, text, keep);
    buf[keep] = '\0';
    unprintable_to_question_marks(buf, keep);
    if (keep < n) memcpy(buf + keep, "...", 4);
    return buf;
}

struct cli_quoted cli_quote(const char *v) {
    struct cli_quoted q;
    cli_printable(v, q.s, 41);
    return q;
}

struct cli_shown cli_shown(const char *path) {
    struct cli_shown s;
    cli_printable(path, s.s, sizeof s.s);
    return s;
}
