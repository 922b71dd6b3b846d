/* SPDX-License-Identifier: MIT */
/* Text of the command line's messages, shared by the argument parser, the
 * batch reader and the commands (cli_text.c; no I/O): a growing string for
 * messages (no fixed-size buffers: a message is as long as it needs), and
 * the bounded ways a user's value or path is shown in one. Every message is
 * one line whatever the user typed: control characters and bytes that are
 * not valid UTF-8 become '?'. */
#ifndef RCPACK_CLI_TEXT_H
#define RCPACK_CLI_TEXT_H

#include <stdarg.h>
#include <stddef.h>

#if defined(__GNUC__)
#define CLI_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define CLI_PRINTF(f, a)
#endif

/* A message being written: cli_text_add appends to it. Start with
 * CLI_TEXT_INIT; cli_text_free when done. Out of memory, it reads "out of
 * memory" (and stays so). */
struct cli_text {
    char *s;
    size_t len, cap;
    int failed;
};
#define CLI_TEXT_INIT {NULL, 0, 0, 0}

/* Appends printf(fmt, ...), control characters and invalid UTF-8 as '?'. */
void cli_text_add(struct cli_text *t, const char *fmt, ...) CLI_PRINTF(2, 3);
void cli_text_vadd(struct cli_text *t, const char *fmt, va_list ap);
/* Appends n bytes of s (NUL bytes end it), made printable as above. */
void cli_text_add_bytes(struct cli_text *t, const char *s, size_t n);
/* The message so far: "" if nothing was added. */
const char *cli_text_str(const struct cli_text *t);
/* 1 if nothing was added. */
int cli_text_empty(const struct cli_text *t);
/* Empties it (the memory is kept). */
void cli_text_clear(struct cli_text *t);
void cli_text_free(struct cli_text *t);
/* The message as a malloc'd string (NULL if out of memory); t is emptied. */
char *cli_text_take(struct cli_text *t);

/* 1 if s is valid UTF-8. */
int cli_valid_utf8(const char *s);

/* text for a message into buf (size >= 4 bytes): control characters and
 * invalid UTF-8 as '?'; if it does not fit, its first size - 4 bytes (or
 * fewer, not to split a character) and "...". Returns buf. */
const char *cli_printable(const char *text, char *buf, size_t size);

/* A user's value quoted in a message: at most 40 bytes (then "..."), as
 * cli_printable. A value, not a buffer to write into. */
struct cli_quoted {
    char s[48];
};
struct cli_quoted cli_quote(const char *v);

/* A path shown in a message: at most CLI_SHOWN_SIZE - 4 bytes (then "..."). */
#define CLI_SHOWN_SIZE 208
struct cli_shown {
    char s[CLI_SHOWN_SIZE];
};
struct cli_shown cli_shown(const char *path);

#endif
