/* Test shim for wine 8 only: Rust's standard library imports ProcessPrng
 * from bcryptprimitives.dll, which every Windows since 10 has and Debian's
 * wine 8 lacks. The shim forwards to RtlGenRandom (advapi32) so that the
 * FMU's DLL can be loaded under wine; it is never shipped in the FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x7fffffff ? 0x7fffffff : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
