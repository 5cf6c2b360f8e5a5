/* Test shim for Wine 8 (Debian 12), which lacks bcryptprimitives.dll: Rust's standard library
 * for Windows 10+ takes its random seeds from ProcessPrng there. Real Windows 10/11 ships the
 * DLL; the shim only lets the test run the packaged LocoTrackWear.dll under that Wine. It
 * forwards to RtlGenRandom (advapi32's SystemFunction036), which Wine has. Built by
 * python_tests/test_windows_dll.py with x86_64-w64-mingw32-gcc next to fmucheck.exe. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len)
{
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!SystemFunction036(data, n))
            return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
