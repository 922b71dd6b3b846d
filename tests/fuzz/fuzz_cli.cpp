// SPDX-License-Identifier: MIT
// libFuzzer harness for the command line's argument parser (cli/cli_args.c,
// every verb, rcpack batch included): the input is split at NUL bytes into
// argv. The parser must accept or give status 2 with a one-line message, and
// never crash, leak or overrun.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

extern "C" {
#include "cli_args.h"
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<std::string> args{"rcpack"};
    std::string cur;
    for (size_t i = 0; i < size && args.size() < 64; ++i) {
        if (data[i] == 0) {
            args.push_back(cur);
            cur.clear();
        } else {
            cur.push_back(static_cast<char>(data[i]));
        }
    }
    if (!cur.empty()) args.push_back(cur);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(&a[0]);
    argv.push_back(nullptr);
    cli_options opt;
    std::memset(&opt, 0, sizeof opt);
    cli_text err = CLI_TEXT_INIT;
    const int s = cli_parse(static_cast<int>(args.size()), argv.data(), &opt, &err);
    const char* msg = cli_text_str(&err);
    if (s == 0) {
        if (opt.action == CLI_PHI && opt.n_components > 0 && !opt.components) std::abort();
        if (opt.action == CLI_BATCH && !opt.batch.input) std::abort();
        if (msg[0] != '\0') std::abort();  // nothing said on success
        cli_free(&opt);
    } else {
        if (s != 2) std::abort();
        if (std::strlen(msg) != err.len && !err.failed) std::abort();  // no NUL inside
        if (std::strchr(msg, '\n')) std::abort();                     // one line
        if (msg[0] == '\0') std::abort();                             // says something
        if (opt.components || opt.batch.psd_dir) std::abort();        // nothing kept
    }
    cli_text_free(&err);
    return 0;
}
