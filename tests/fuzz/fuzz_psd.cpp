// libFuzzer harness for the PSD file parser (cli/psd_file.c, issue 8): the
// input is the file's text. psd_read must accept it or give an error naming
// a line, never crash, leak or overrun; accepted data must then add to a
// distribution (or be rejected with a status) and pack.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" {
#include "psd_file.h"
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static char path[] = "/tmp/rcpack_fuzz_psd_XXXXXX";
    static int fd = -1;
    if (fd < 0 && (fd = mkstemp(path)) < 0) std::abort();
    if (ftruncate(fd, 0) != 0 || pwrite(fd, data, size, 0) != static_cast<ssize_t>(size)) std::abort();
    psd_data psd;
    std::memset(&psd, 0, sizeof psd);
    char err[PSD_ERROR_SIZE];
    std::memset(err, 'x', sizeof err);
    if (psd_read(path, &psd, err) == 0) {
        rcp_dist* d = nullptr;
        if (rcp_dist_create(&d) != RCP_SUCCESS) std::abort();
        if (psd_add(d, &psd, 1.0) == RCP_SUCCESS) {
            double phi = -1;
            const int s = rcp_phi(d, 257, &phi);
            if (s == RCP_SUCCESS && !(phi > 0.0 && phi <= 1.0)) std::abort();
        }
        rcp_dist_destroy(d);
        psd_free(&psd);
    } else {
        if (!std::memchr(err, '\0', sizeof err) || err[0] == '\0') std::abort();
    }
    return 0;
}
