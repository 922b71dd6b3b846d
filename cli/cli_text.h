/* Text of the command line's messages, shared by the argument parser, the
 * PSD file reader and the commands: one line each, whatever the user typed
 * (cli_text.c; no I/O). */
#ifndef RCPACK_CLI_TEXT_H
#define RCPACK_CLI_TEXT_H

#include <stdarg.h>
#include <stddef.h>

/* 1 if s is valid UTF-8. */
int cli_valid_utf8(const char *s);

/* vsnprintf into out (size bytes), control characters and bytes that are
 * not valid UTF-8 then turned into '?' (a sequence cut at the end dropped). */
void cli_vformat(char *out, size_t size, const char *fmt, va_list ap);

/* text for a message into buf (size >= 4 bytes): control characters and
 * invalid UTF-8 as '?'; if it does not fit, its first size - 4 bytes (or
 * fewer, not to split a character) and "...". Returns buf. */
const char *cli_printable(const char *text, char *buf, size_t size);

/* A user value quoted in a message: at most 40 bytes (then "..."), as
 * cli_printable. */
struct cli_quoted {
    char s[48];
};
struct cli_quoted cli_quote(const char *v);

#endif
