/* Text of the command line's messages (see cli_text.h). */
#define _POSIX_C_SOURCE 200809L /* strnlen */
#include "cli_text.h"

#include <stdio.h>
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

void cli_vformat(char *out, size_t size, const char *fmt, va_list ap) {
    const int n = vsnprintf(out, size, fmt, ap);
    if (n >= 0 && (size_t)n >= size && size > 1) {
        /* Cut short: drop a sequence split at the end. */
        size_t len = strlen(out), i = len;
        while (i > 0 && ((unsigned char)out[i - 1] & 0xC0) == 0x80) --i;
        if (i > 0 && (unsigned char)out[i - 1] >= 0xC0 && utf8_length((unsigned char *)out + i - 1, len - i + 1) == 0)
            out[i - 1] = '\0';
    }
    unprintable_to_question_marks(out, size);
}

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
