// Default sanitizer options compiled into every executable of a JAM_SANITIZE build (tests,
// jamscope, benchmarks), so a sanitizer binary run by hand behaves as under tools/test.
// Options given in $ASAN_OPTIONS / $LSAN_OPTIONS are parsed after these and win key by key.
//
// intercept_tls_get_addr=0: GCC 12's sanitizer runtime (as every one up to GCC 13 and LLVM 16)
// intercepts __tls_get_addr and takes a dynamic TLS block to carry a glibc <= 2.24 header when
// its start address modulo 4096 equals that header's size; it then reads the two words before the
// block as a (begin, size) range. Since glibc 2.25 there is no such header, a malloc'd block
// lands on that offset by chance, and LeakSanitizer's stop-the-world tracer scans a garbage range
// at exit: "Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error", after every
// test in the process passed. Only libraries with dynamic TLS (dlopen()ed libOSMesa / libLLVM /
// libEGL here) take that path, hence a failure about once in a hundred GL-using test processes.
// See google/sanitizers#1322. Without the interceptor, LeakSanitizer does not scan dynamic TLS
// blocks as roots; jamscope keeps no heap pointers in thread-local storage, and what Mesa keeps
// there is covered by tools/lsan.supp. Leak checking itself stays on.
extern "C" const char* __asan_default_options() { return "intercept_tls_get_addr=0"; }
extern "C" const char* __lsan_default_options() { return "intercept_tls_get_addr=0"; }
