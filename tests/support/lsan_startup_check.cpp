// Leaks on purpose, once in a static initialiser and once in main: tools/lsan_startup.cpp
// must leave both to LeakSanitizer (tests/CMakeLists.txt checks that it reports them).
#include <cstdio>
#include <cstdlib>

namespace {

void* volatile sink = nullptr;

struct LeaksAtStartUp {
  LeaksAtStartUp() {
    sink = std::malloc(33);
    sink = nullptr;
  }
} leaks_at_start_up;

}  // namespace

int main() {
  sink = std::malloc(77);
  sink = nullptr;
  std::puts("leaked 33 bytes before main and 77 in it");
}
