/* A test-only stand-in for Windows 10's bcryptprimitives.dll, which Wine 8 lacks: Rust's
 * standard library on Windows imports ProcessPrng from it. This one fills the buffer
 * from advapi32's RtlGenRandom (SystemFunction036), which Wine has. tests/win64.sh builds
 * it with mingw-w64 next to the Windows test program; it never goes into an FMU (on
 * Windows 10 and later the system's own DLL is used). */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
