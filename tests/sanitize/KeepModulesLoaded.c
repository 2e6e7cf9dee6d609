/* Preloaded into every test process of the sanitizer build (LD_PRELOAD, see CMakePresets.json):
 * dlclose does nothing, so no shared object is unmapped before LeakSanitizer scans memory at exit.
 * Mesa unloads its GL driver in eglTerminate and when Qt closes the X display; the driver's data
 * (which holds pointers to what it allocated) then vanishes from the scan, its live allocations look
 * leaked, and their stacks point into unmapped memory that no suppression can name. Built without
 * sanitizers: it is also loaded into sh, xvfb-run and other uninstrumented programs. */
int dlclose(void* handle)
{
    (void)handle;
    return 0;
}
