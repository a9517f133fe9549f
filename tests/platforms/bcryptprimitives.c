/* Test-only stand-in for Windows' bcryptprimitives.dll, for running the win64 FMU binaries
 * under wine (issue 17, docs/platforms.md). It is never part of a shipped FMU.
 *
 * Rust's std (1.78 and later) gets random bytes from ProcessPrng in bcryptprimitives.dll, which
 * every Windows 10 has; Debian 12's wine 8.0 has no such DLL. This one answers ProcessPrng with
 * BCryptGenRandom (the system-preferred RNG), which wine implements. `cargo xtask test` builds it
 * with mingw-w64 next to the test driver, where the Windows loader looks first.
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG chunk = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (!BCRYPT_SUCCESS(BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG)))
            return FALSE;
        data += chunk;
        len -= chunk;
    }
    return TRUE;
}
