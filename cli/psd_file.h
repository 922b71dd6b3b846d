/* Reading a measured particle-size distribution from a text file (issue 8),
 * for the command line (`rcpack phi --psd FILE`) and any other caller. C99,
 * speaks only the public header include/rcpack.h. No global state.
 *
 * Two formats, told apart by the number of fields in the first data row:
 *
 *   size classes (laser diffraction, sieving): three fields per row,
 *       lower edge, upper edge, volume (or mass) percent of the class
 *     e.g.  "0.5, 0.8, 10.2". Rows in increasing size, each class starting
 *     where the previous one ended; the percents sum to 100 (within 0.5%, as
 *     rcp_dist_add_table requires). Passed to rcp_dist_add_table with
 *     shares = percent / 100.
 *
 *   sample (image analysis, a DEM run): one diameter per row, optionally
 *     followed by a number weight (how many particles it stands for); rows
 *     in any order. Passed to rcp_dist_add_sample.
 *
 * Fields are separated by commas or semicolons (if a line has one; empty
 * fields count) or else by blanks. Blank lines and lines starting with '#'
 * are skipped, and so is one header line (a first row in which no field is a
 * number, e.g. "size_um,volume_percent").
 * Numbers are C decimal or exponent notation (a decimal point, not a comma).
 * Any other malformed row is an error naming its line number. */
#ifndef RCPACK_PSD_FILE_H
#define RCPACK_PSD_FILE_H

#include <stddef.h>
#include <stdint.h>

#include "rcpack.h"

#ifdef __cplusplus
extern "C" {
#endif

enum psd_kind { PSD_TABLE = 1, PSD_SAMPLE = 2 };

struct psd_data {
    enum psd_kind kind;
    int64_t n;         /* classes (table) or diameters (sample) */
    double *edges;     /* table: n + 1 class edges; else NULL */
    double *shares;    /* table: n volume fractions (percent / 100); else NULL */
    double *diameters; /* sample: n diameters; else NULL */
    double *weights;   /* sample: n number weights, or NULL if the file gave none */
};

/* Length of the message buffers. */
#define PSD_ERROR_SIZE 256

/* Parses text[0..len-1]; name is used in messages ("NAME:LINE: ..."). On
 * success returns 0 and fills *out (free with psd_free). On error returns
 * -1, leaves *out empty (all zero) and writes a one-line message to err
 * (at most PSD_ERROR_SIZE bytes): the line number and what is wrong. Values
 * are checked as far as a row shows (a number, edges > 0 and increasing,
 * classes contiguous, percent >= 0, diameters > 0, weights >= 0); the sum of
 * the percents is left to rcp_dist_add_table. */
int psd_parse(const char *text, size_t len, const char *name, struct psd_data *out, char err[PSD_ERROR_SIZE]);

/* Reads and parses a file; as psd_parse, also for an unreadable file. */
int psd_read(const char *path, struct psd_data *out, char err[PSD_ERROR_SIZE]);

/* Adds the data to d as one component of occluded volume `volume`
 * (rcp_dist_add_table or rcp_dist_add_sample); returns their status. */
int psd_add(rcp_dist *d, const struct psd_data *data, double volume);

void psd_free(struct psd_data *data);

#ifdef __cplusplus
}
#endif

#endif
