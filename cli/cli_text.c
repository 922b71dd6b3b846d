/* Text of the command line's messages (see cli_text.h). */
#include "cli_text.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

static void unprintable_to_question_marks(char *s, size_t n) {
    for (size_t i = 0; i < n && s[i]; ++i)
        if (iscntrl((unsigned char)s[i])) s[i] = '?';
}

void cli_vformat(char *out, size_t size, const char *fmt, va_list ap) {
    vsnprintf(out, size, fmt, ap);
    unprintable_to_question_marks(out, size);
}

const char *cli_printable(const char *text, char *buf, size_t size) {
    const size_t n = strlen(text);
    const size_t keep = n < size ? n : size - 4;
    memcpy(buf, text, keep);
    buf[keep] = '\0';
    unprintable_to_question_marks(buf, keep);
    if (keep < n) memcpy(buf + keep, "...", 4);
    return buf;
}
