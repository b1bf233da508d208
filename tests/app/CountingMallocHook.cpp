// app_tests' one counting malloc hook (malloc/calloc/realloc interposed for the executable);
// tests read the count through tests/app/AppAllocations.h.
#include "tests/support/CountingMalloc.h"
#include "tests/app/AppAllocations.h"

namespace lpctl_test {
long appAllocations() { return lpctl_support::allocations(); }
}  // namespace lpctl_test
