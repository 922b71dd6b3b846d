// SPDX-License-Identifier: MIT
// libFuzzer harness for rcpack batch's input reader and --resume check
// (cli/batch_jobs.c, cli/batch_rows.c). The first byte picks the format
// (even: JSON Lines, odd: CSV); the rest, up to a NUL byte, is the input;
// after it, the text of an "existing output" appended to this input's head.
// Every line must become a valid job or a job with a one-line message, and
// the resume check must accept or refuse with a message: never crash, leak
// or overrun.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

extern "C" {
#include "batch_jobs.h"
#include "batch_rows.h"
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const batch_format format = data[0] & 1 ? BATCH_CSV : BATCH_JSONL;
    const char* text = reinterpret_cast<const char*>(data + 1);
    const void* nul = std::memchr(text, 0, size - 1);
    const size_t len = nul ? static_cast<const char*>(nul) - text : size - 1;
    batch_defaults defaults{1e-4, 0, "dir"};
    batch_input in;
    cli_text err = CLI_TEXT_INIT;
    const int s = batch_parse(text, len, format, &defaults, &in, &err);
    if (s != 0) {
        const char* msg = cli_text_str(&err);
        if (s != 2 || std::strchr(msg, '\n') || !msg[0]) std::abort();
        cli_text_free(&err);
        return 0;
    }
    if (!cli_text_empty(&err)) std::abort();
    for (size_t i = 0; i < in.n_jobs; ++i) {
        const batch_job& j = in.jobs[i];
        if (i && j.line <= in.jobs[i - 1].line) std::abort();
        if (j.error) {
            if (!j.error[0] || std::strchr(j.error, '\n')) std::abort();
        } else {
            if (!j.id || !j.id[0] || j.opt.n_components == 0 || !j.opt.components) std::abort();
            for (size_t k = 0; k < j.opt.n_components; ++k) {
                const cli_component& c = j.opt.components[k];
                if (!c.psd_path && !(c.d43 > 0.0 && c.sigma >= 0.0 && c.volume >= 0.0)) std::abort();
            }
        }
    }
    char* head = batch_output_head(format, text, len, in.n_jobs, &defaults, 0, 0);
    if (!head) std::abort();
    if (nul) {
        std::string old = head;
        old.append(static_cast<const char*>(nul) + 1, text + size - 1 - (static_cast<const char*>(nul) + 1));
        size_t k = 0, keep = 0, failed = 0;
        const int r = batch_resume_point(old.data(), old.size(), head, format, &in, &k, &keep, &failed, &err);
        if (r == 0 && (k > in.n_jobs || keep > old.size() || failed > k || !cli_text_empty(&err))) std::abort();
        if (r != 0 && (r != 2 || cli_text_empty(&err) || std::strchr(cli_text_str(&err), '\n'))) std::abort();
        cli_text_free(&err);
    }
    std::free(head);
    batch_input_free(&in);
    return 0;
}
