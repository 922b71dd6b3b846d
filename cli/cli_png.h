/* SPDX-License-Identifier: MIT */
/* rcpack pack3d --picture (cli_png.c): a packing drawn as shaded discs,
 * and the PNG file that holds the picture, written without a compression
 * library: the image data goes into "stored" (uncompressed) deflate
 * blocks, which every PNG reader accepts, with the CRC-32 and Adler-32
 * checksums computed here. No I/O but the bytes handed to the caller's
 * stream. */
#ifndef RCPACK_CLI_PNG_H
#define RCPACK_CLI_PNG_H

#include <stdint.h>
#include <stdio.h>

/* The picture's side in pixels. */
#define CLI_PICTURE_SIZE 800

/* The 8 bytes every PNG file starts with (no NUL among them, so that the
 * output writer can write them as the file's first "line"). */
#define CLI_PNG_SIGNATURE "\x89PNG\r\n\x1a\n"

/* The PNG of a width x height 8-bit RGB image (rgb: 3 bytes a pixel, rows
 * top to bottom), without its signature (written first by the caller),
 * onto out (its write errors are the caller's to find). 0; -1 if width or
 * height is out of range (1 to 2^20); -2 out of memory. */
int png_write_rgb(FILE *out, int width, int height, const unsigned char *rgb);

/* Draws the n spheres of a periodic cube of side box (positions: x, y, z
 * of each in [0, box); radii) as seen along -z (orthographic, the box
 * filling the image but a margin): discs shaded by a Lambert light from
 * the upper left, drawn far to near (painter's order by z), coloured by
 * radius on a ramp from blue (smallest) to red (largest), by log radius;
 * a disc crossing a side of the box is drawn where its periodic images
 * come in on the other side. rgb: size * size * 3 bytes, filled. */
void picture_draw(unsigned char *rgb, int size, int64_t n, const double *positions, const double *radii,
                  double box);

#endif
