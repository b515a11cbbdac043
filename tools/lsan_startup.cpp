// Linked into every executable of an AddressSanitizer build (stabgeom and the test
// programs; tools/test.sh's second pass): LeakSanitizer ignores what shared libraries
// allocate while they initialise, before any code of ours runs.
//
// Why: libcln (under GiNaC) leaks one object of 26 bytes in its own initialisation, in every
// process. LeakSanitizer reports it at exit, and before it can match the report against
// tools/lsan.supp it symbolises the stack, reading debug information: 0.16 s of the 0.30 s
// that a sanitized `stabgeom --version` took, in each of the 232 processes of the pass
// that reported it.
//
// How: an executable's .preinit_array runs before the initialisers of its shared libraries,
// and its .init_array after all of them. In between, the main thread (the only one)
// allocates with leak checking disabled, so those objects are marked ignored. This unit's
// constructor has the first priority of the executable's own, so a leak in any
// initialiser of ours, and everything after, is still checked.
#include <sanitizer/lsan_interface.h>

namespace {

void ignore_library_initialisers() { __lsan_disable(); }

[[gnu::used, gnu::section(".preinit_array")]] void (*const preinit_entry)() = ignore_library_initialisers;

[[gnu::constructor(101)]] void check_from_here_on() { __lsan_enable(); }

}  // namespace
