/* Test-only stand-in for Windows' bcryptprimitives.dll under Wine 8, which lacks
 * ProcessPrng: Rust's standard library on Windows imports it (for the random keys of its
 * hash maps) and the DLL under test fails to load without it. Built as
 * bcryptprimitives.dll with x86_64-w64-mingw32-gcc and placed beside the test program
 * only (tests/platforms.rs); never shipped in an FMU. ProcessPrng is forwarded to
 * RtlGenRandom (SystemFunction036 in advapi32.dll), which Wine has. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG n = length > 0x40000000u ? 0x40000000u : (ULONG)length;
        if (!SystemFunction036(data, n)) {
            return FALSE;
        }
        data += n;
        length -= n;
    }
    return TRUE;
}
