// SPDX-License-Identifier: MIT
// Shared by the capi/*.cpp files: the public header with default symbol
// visibility, and the status helpers of the extern "C" layer.
//
// The library is compiled with -fvisibility=hidden (and linked with the
// version script capi/rcpack.map): only the functions declared in
// include/rcpack.h are exported. A capi file must include this header before
// (or instead of) rcpack.h, or its functions stay hidden; the CTest test
// `exported_symbols` catches a header function that is not exported.
#pragma once

#if defined(__GNUC__)
#pragma GCC visibility push(default)
#endif
#include "rcpack.h"
#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#include <new>
#include <type_traits>

#include "common/status.hpp"

namespace rcpack_capi {

constexpr int code(rcpack::Status s) { return static_cast<int>(s); }

// Runs f (returning a kernel Status or an RCP_* int), turning any escaping
// exception into a status.
template <class F>
int guarded(F&& f) noexcept {
    try {
        if constexpr (std::is_same_v<decltype(f()), rcpack::Status>)
            return code(f());
        else
            return f();
    } catch (const std::bad_alloc&) {
        return RCP_ENOMEM;
    } catch (...) {
        return RCP_EINTERNAL;
    }
}

}  // namespace rcpack_capi
